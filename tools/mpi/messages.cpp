#include "tools/mpi/messages.hpp"

#include <chrono>
#include <climits>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace theo::mpi {

namespace {

/// Sleep between tests of a pending request: short against a task (a sweep chunk ~0.1-1 s), long
/// enough that a waiting rank takes no core from the flying threads.
constexpr std::chrono::microseconds kPollSleep{200};

void wait_sleeping(MPI_Request& request) {
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(kPollSleep);
  }
}

}  // namespace

bool try_receive(Message& out, int source) {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return false;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  out.source = status.MPI_SOURCE;
  out.tag = status.MPI_TAG;
  out.bytes.resize(static_cast<std::size_t>(count));
  MPI_Recv(out.bytes.data(), count, MPI_BYTE, out.source, out.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return true;
}

void send_bytes(int dest, int tag, const void* bytes, std::size_t size) {
  if (size > static_cast<std::size_t>(INT_MAX)) throw std::runtime_error("MPI message over 2 GiB");
  MPI_Request request;
  MPI_Isend(bytes, static_cast<int>(size), MPI_BYTE, dest, tag, MPI_COMM_WORLD, &request);
  wait_sleeping(request);
}

void send_text(int dest, int tag, const std::string& text) { send_bytes(dest, tag, text.data(), text.size()); }

void send_assign(int dest, std::int64_t value) { send_bytes(dest, kAssign, &value, sizeof value); }

std::int64_t receive_assign() {
  std::int64_t value = kCancel;
  MPI_Request request;
  MPI_Irecv(&value, sizeof value, MPI_BYTE, 0, kAssign, MPI_COMM_WORLD, &request);
  wait_sleeping(request);
  return value;
}

void cancel_waiting_ranks(std::ptrdiff_t waiting) {
  while (waiting > 0) {
    Message m;
    if (!try_receive(m)) {
      std::this_thread::sleep_for(kPollSleep);
      continue;
    }
    send_assign(m.source, kCancel);
    --waiting;
  }
}

void report_failure(const std::string& message) {
  send_text(0, kFailed, message);
  receive_assign();
}

}  // namespace theo::mpi
