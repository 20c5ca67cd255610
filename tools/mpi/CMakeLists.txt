# tools/mpi/: sweeps and optimizations over MPI ranks (Open MPI's C API): the TaskRanks of a run
# launched by mpirun or srun, as the module libtheo_mpi.so that `theo` loads only then
# (tools/run/mpi_ranks.hpp). Self-contained: MPI, oneTBB and the app layer's headers.
find_package(MPI REQUIRED COMPONENTS C)
add_library(theo_mpi MODULE messages.cpp mpi_module.cpp mpi_session.cpp mpi_task_ranks.cpp)
target_include_directories(theo_mpi PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(theo_mpi PRIVATE MPI::MPI_C TBB::tbb)
# The C API from C++: no deprecated MPI C++ bindings (they would need libmpi_cxx).
target_compile_definitions(theo_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
set_target_properties(theo_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
