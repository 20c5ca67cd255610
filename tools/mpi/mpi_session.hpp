#pragma once
/// MPI for the lifetime of one `theo` process (Open MPI, the C API). This module is loaded only
/// when an MPI launcher started the process (tools/run/mpi_ranks.hpp): a plain `theo` never
/// touches MPI and behaves as a one-process program.
#include <string>

namespace theo::mpi {

class Session {
 public:
  /// Initializes MPI (thread level "funneled": only the main thread calls MPI).
  Session(int& argc, char**& argv);
  /// Finalizes MPI.
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// This process's node (MPI_Get_processor_name).
  const std::string& host() const { return host_; }

 private:
  int rank_ = 0, size_ = 1;
  std::string host_;
};


}  // namespace theo::mpi
