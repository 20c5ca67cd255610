#pragma once
/// The MPI messages of the task farm (tools/mpi/mpi_task_ranks.hpp, which lists what each tag
/// carries), on MPI_COMM_WORLD, and the sleeping sends and receives they go through: ranks share
/// cores with the flying threads, so waits sleep between tests instead of spinning.
#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

namespace theo::mpi {

enum Tag : int {
  kRequest = 1, kAbandon = 3, kFailed = 4, kResult = 5, kPartial = 6,
  kAssign = 10, kTask = 11, kHalt = 12, kShare = 13, kSplit = 14, kPiece = 15, kPieceDone = 16, kKept = 17,
};
/// kAssign values: the phase is over.
inline constexpr std::int64_t kStop = -1;         ///< no more work: end normally
inline constexpr std::int64_t kCancel = -2;       ///< rank 0 failed (it reports why): end with exit 2
inline constexpr std::int64_t kInterrupted = -3;  ///< the run was interrupted: end with exit 130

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
