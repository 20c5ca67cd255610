#include "mpi/mpi_session.hpp"

#include <mpi.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

namespace theo::mpi {

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}

Session::Session(int& argc, char**& argv) {
  if (launched_by_mpi()) {
    int provided = 0;
    if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
      throw std::runtime_error("MPI_Init_thread failed");
    }
    if (provided < MPI_THREAD_FUNNELED) {
      MPI_Finalize();
      throw std::runtime_error("MPI does not provide MPI_THREAD_FUNNELED");
    }
    active_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    char name[MPI_MAX_PROCESSOR_NAME] = {};
    int length = 0;
    MPI_Get_processor_name(name, &length);
    host_.assign(name, static_cast<std::size_t>(length));
  } else {
    char name[256] = {};
    gethostname(name, sizeof name - 1);
    host_ = name;
  }
}

Session::~Session() {
  if (active_) MPI_Finalize();
}

}  // namespace theo::mpi
