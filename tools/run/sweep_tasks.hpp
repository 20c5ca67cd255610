#pragma once
/// The tasks of a sweep over a run's ranks and their outputs as bytes (tools/run/task_ranks.hpp):
/// a whole chunk of /cases (kSweepChunkRows cases) to fly, and the chunk flown and encoded
/// (shuffle + deflate, as H5Dwrite_chunk stores it). Exact encodings: a chunk flown on another rank
/// is the same bytes as one flown here.
#include <cstdint>
#include <vector>

#include "io/results/sweep_chunk.hpp"

namespace theo::run {

/// Fly chunk `index`; count successes from case `count_from` on (the rows before it were committed
/// by an earlier run and are flown again only to rebuild the chunk).
struct ChunkTask {
  std::uint64_t index = 0, count_from = 0;
};
std::vector<std::uint8_t> encode_chunk_task(const ChunkTask& task);
ChunkTask decode_chunk_task(const std::vector<std::uint8_t>& bytes);

/// A flown chunk; empty bytes for a chunk whose flight was stopped before it was complete.
std::vector<std::uint8_t> encode_chunk(const EncodedChunk& chunk);
/// The chunk in `bytes`; throws std::runtime_error when it is malformed or has not `columns` columns.
EncodedChunk decode_chunk(const std::vector<std::uint8_t>& bytes, std::size_t columns);

}  // namespace theo::run
