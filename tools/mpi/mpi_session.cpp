#include "tools/mpi/mpi_session.hpp"

#include <mpi.h>

#include <cstdlib>
#include <stdexcept>

namespace theo::mpi {

/// Open MPI busy-polls while a rank waits for a message. A THEO rank is never idle for long, but
/// rank 0 runs its in-order writer beside its flying threads, so a spinning wait takes a core
/// from them: measured on 2 cores, 2 ranks x 1 thread lost 7-9 % against 1 rank x 2 threads with
/// polling, 2-4 % with yielding (bench/README.md). Yield unless the user chose otherwise (the
/// environment, an mpirun --mca option or a parameter file set the variable first).
constexpr const char* kYieldWhenIdleVariable = "OMPI_MCA_mpi_yield_when_idle";

Session::Session(int& argc, char**& argv) {
  setenv(kYieldWhenIdleVariable, "1", /*overwrite=*/0);
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Init_thread failed");
  }
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("MPI does not provide MPI_THREAD_FUNNELED");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  char name[MPI_MAX_PROCESSOR_NAME] = {};
  int length = 0;
  MPI_Get_processor_name(name, &length);
  host_.assign(name, static_cast<std::size_t>(length));
}

Session::~Session() { MPI_Finalize(); }

}  // namespace theo::mpi
