#pragma once
/// The messages of a distributed sweep (tools/mpi/mpi_sweep_ranks.hpp), on MPI_COMM_WORLD:
///
///   follower -> rank 0   kRequest  "host\nthreads"        first message: ready for a chunk
///                        kChunk    an encoded chunk       done; also asks for the next one
///                        kAbandon  chunk index (int64)    interrupted before the chunk was complete:
///                                                         this rank ends, the chunk goes to another
///                        kFailed   error text             this rank cannot go on
///   rank 0 -> follower   kAssign   int64: a chunk index, or kStop / kCancel
///
/// Every follower message gets exactly one kAssign in reply, and a follower ends on kStop or
/// kCancel, so rank 0 knows when every rank is done. Waits sleep between tests instead of spinning:
/// ranks share cores with the flying threads.
#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

#include "io/results/sweep_chunk.hpp"

namespace theo::mpi {

/// kResult, kPartial, kTask, kHalt and the piece tags (kShare ... kPieceDone) belong to the task
/// farm of `theo optimize` (tools/mpi/mpi_task_ranks.hpp), which uses the other tags and kAssign values
/// the same way.
enum Tag : int {
  kRequest = 1, kChunk = 2, kAbandon = 3, kFailed = 4, kResult = 5, kPartial = 6,
  kAssign = 10, kTask = 11, kHalt = 12, kShare = 13, kSplit = 14, kPiece = 15, kPieceDone = 16, kKept = 17,
};
/// kAssign values that are not chunk indices.
inline constexpr std::int64_t kStop = -1;         ///< no more work: end normally
inline constexpr std::int64_t kCancel = -2;       ///< rank 0 failed (it reports why): end with exit 2
inline constexpr std::int64_t kInterrupted = -3;  ///< the run was interrupted: end with exit 130

/// An EncodedChunk as one byte message: index, rows, successes, column count, column sizes (uint64
/// each), then the column bytes.
std::vector<std::uint8_t> pack_chunk(const EncodedChunk& chunk);
/// The inverse; throws std::runtime_error on a malformed message.
EncodedChunk unpack_chunk(const std::vector<std::uint8_t>& bytes, std::size_t expected_columns);

/// A message received whole (any source, any tag).
struct Message {
  int source = 0, tag = 0;
  std::vector<std::uint8_t> bytes;
  std::string text() const { return std::string(bytes.begin(), bytes.end()); }
};
/// Receives one pending message from `source` (any rank by default) if there is one (MPI_Iprobe,
/// then MPI_Recv).
bool try_receive(Message& out, int source = MPI_ANY_SOURCE);

/// Sends `bytes` to `dest` with `tag`, sleeping while the send is pending.
void send_bytes(int dest, int tag, const void* bytes, std::size_t size);
void send_text(int dest, int tag, const std::string& text);
void send_assign(int dest, std::int64_t value);
/// Waits (sleeping) for rank 0's next kAssign.
std::int64_t receive_assign();

/// Rank 0 failed while `waiting` other ranks each owe it one message (their first of a phase):
/// answers each of them with kCancel, so none waits for rank 0 forever.
void cancel_waiting_ranks(std::ptrdiff_t waiting);
/// Another rank failed with `message`: tells rank 0 (kFailed), which reports it, and waits for its
/// answer (kStop: rank 0 goes on without this rank; kCancel: it failed too). Either way this rank ends.
void report_failure(const std::string& message);

}  // namespace theo::mpi
