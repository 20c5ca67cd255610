#pragma once
/// MPI for the lifetime of one `theo` process (Open MPI, the C API). MPI is initialized only when
/// an MPI launcher started the process (mpirun/mpiexec, or srun under Slurm): the same binary run
/// plainly never touches MPI and behaves as a one-process program.
#include <string>

namespace theo::mpi {

class Session {
 public:
  /// Initializes MPI (thread level "funneled": only the main thread calls MPI) when launched by an
  /// MPI launcher; otherwise rank 0 of 1.
  Session(int& argc, char**& argv);
  /// Finalizes MPI if it was initialized.
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// This process's node (MPI_Get_processor_name, or the host name without MPI).
  const std::string& host() const { return host_; }

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
  std::string host_;
};

/// True when an MPI launcher's environment is present (Open MPI's mpirun, PMIx as set by srun
/// --mpi=pmix, or PMI-1/2).
bool launched_by_mpi();

}  // namespace theo::mpi
