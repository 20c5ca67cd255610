# tools/mpi/: sweeps and optimizations over MPI ranks (Open MPI's C API): the TaskRanks of a run
# launched by mpirun or srun.
find_package(MPI REQUIRED COMPONENTS C)
add_library(theo_mpi STATIC messages.cpp mpi_session.cpp mpi_task_ranks.cpp)
target_link_libraries(theo_mpi PUBLIC theo_run MPI::MPI_C)
# The C API from C++: no deprecated MPI C++ bindings (they would need libmpi_cxx).
target_compile_definitions(theo_mpi PUBLIC OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
