#include "tools/run/sweep_tasks.hpp"

#include <stdexcept>
#include <string>

#include "tools/run/byte_codec.hpp"

namespace theo::run {

std::vector<std::uint8_t> encode_chunk_task(const ChunkTask& task) { return encode_plain(task); }

ChunkTask decode_chunk_task(const std::vector<std::uint8_t>& bytes) {
  return decode_plain<ChunkTask>(bytes, "sweep chunk task");
}

std::vector<std::uint8_t> encode_chunk(const EncodedChunk& chunk) {
  ByteWriter w;
  w.put(chunk.index);
  w.put(chunk.rows);
  w.put(chunk.successes);
  w.put<std::uint64_t>(chunk.columns.size());
  for (const auto& c : chunk.columns) w.put_vector(c);
  return w.take();
}

EncodedChunk decode_chunk(const std::vector<std::uint8_t>& bytes, std::size_t columns) {
  ByteReader r(bytes, "sweep chunk");
  EncodedChunk c;
  c.index = r.get<std::uint64_t>();
  c.rows = r.get<std::uint64_t>();
  c.successes = r.get<std::uint64_t>();
  if (r.get<std::uint64_t>() != columns) throw std::runtime_error("sweep chunk: wrong column count");
  for (std::size_t k = 0; k < columns; ++k) c.columns.push_back(r.get_vector<std::uint8_t>());
  if (!r.at_end()) throw std::runtime_error("sweep chunk: trailing bytes");
  return c;
}

}  // namespace theo::run
