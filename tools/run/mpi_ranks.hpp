#pragma once
/// A run's MPI ranks as the program sees them: the MPI layer (tools/mpi/) is a module `theo` loads
/// only when an MPI launcher started it (mpirun/mpiexec, or srun under Slurm), so a plain `theo`
/// never loads Open MPI. The module's entry point is
///   extern "C" theo::run::MpiRanks* theo_mpi_start(int* argc, char*** argv);
/// which initializes MPI for the whole process (before the command line is parsed: MPI_Init may
/// edit argv); deleting the object finalizes it.
#include <cstdlib>
#include <string>

#include "tools/run/task_ranks.hpp"

namespace theo::run {

class MpiRanks {
 public:
  virtual ~MpiRanks() = default;
  /// The ranks of the run, or null when the launcher started one rank (it runs as one process).
  virtual TaskRanks* tasks() = 0;
  /// The command failed on this rank with `message`: makes sure no rank waits for it forever
  /// (tools/mpi/mpi_task_ranks.hpp). Returns whether this process should print the message.
  virtual bool settle_failure(const std::string& message) = 0;
};

/// True when an MPI launcher's environment is present (Open MPI's mpirun, PMIx as set by srun
/// --mpi=pmix, or PMI-1/2).
inline bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}

/// The type of the module's entry point.
using MpiStart = MpiRanks* (*)(int* argc, char*** argv);

}  // namespace theo::run
