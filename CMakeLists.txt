cmake_minimum_required(VERSION 3.25)
project(theo VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

# Release with optimisation unless the user asks otherwise: sweeps are the product.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The layers' static libraries are linked into `theo` and into the modules it loads (shared
# objects), so all code is position-independent; symbols are hidden (each module exports only its
# entry point), which keeps calls within a module direct, as in an executable.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
add_compile_options(-Wall -Wextra -Wpedantic)
# scripts/run.sh (its main job and the tests CI runs) turns warnings into errors, so the build stays
# warning-free on the Debian 12 toolchain; off by default, so a newer compiler's new warnings do not
# stop a plain `cmake` user's build.
option(THEO_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI)" OFF)
if(THEO_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()

# Every dependency comes from a Debian 12 package (see scripts/run.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(ZLIB REQUIRED)  # the sweep writer deflates chunks itself, in parallel
# NLopt: Debian libnlopt-dev ships the CMake config "nlopt" (target NLopt::nlopt, the C library with
# every algorithm); libnlopt-cxx-dev adds the header-only C++ wrapper nlopt.hpp we include.
find_package(NLopt CONFIG REQUIRED)
# pagmo2 (ESA): the global searches (engine/optimize/global_search.hpp).
find_package(Pagmo CONFIG REQUIRED)

# Engine version for provenance: git describe, refreshed at every build (tools/cli/version.cmake).
set(THEO_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/theo/version.hpp)
add_custom_target(theo_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${THEO_VERSION_HEADER}
          -P ${CMAKE_SOURCE_DIR}/tools/cli/version.cmake
  BYPRODUCTS ${THEO_VERSION_HEADER} VERBATIM)

# Installation layout (cmake --install BUILD --prefix PREFIX): PREFIX/bin/theo and its plot scripts
# in PREFIX/share/theo/plot, which an installed theo finds relative to its executable
# (tools/cli/cli_python_plot.hpp); a theo in this build directory uses the source tree's scripts.
include(GNUInstallDirs)
set(THEO_PLOT_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/theo/plot)
file(RELATIVE_PATH THEO_PLOT_DIR_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${THEO_PLOT_INSTALL_DIR})
# The modules theo loads when a command needs them (tools/cli/program_modules.hpp): PREFIX/lib/theo.
set(THEO_MODULE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/theo)
file(RELATIVE_PATH THEO_MODULE_DIR_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${THEO_MODULE_INSTALL_DIR})

# The layers, each its own targets with explicit sources; dependencies point one way:
#   engine -> io -> tools/run (the application layer) -> {tools/mpi, tools/cli}.
add_subdirectory(engine)
add_subdirectory(io)
add_subdirectory(tools/run)
add_subdirectory(tools/cli)
# tools/mpi/: sweeps and optimizations over MPI ranks, on by default where MPI is installed; the
# same theo runs without mpirun (it loads the MPI module only under an MPI launcher).
find_package(MPI COMPONENTS C)
option(THEO_WITH_MPI "Build the MPI module (tools/mpi/)" ${MPI_C_FOUND})
if(THEO_WITH_MPI)
  add_subdirectory(tools/mpi)
  add_dependencies(theo theo_mpi)
  install(TARGETS theo_mpi LIBRARY DESTINATION ${THEO_MODULE_INSTALL_DIR})
endif()
install(TARGETS theo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS theo_files_module LIBRARY DESTINATION ${THEO_MODULE_INSTALL_DIR})
file(GLOB THEO_PLOT_SCRIPTS CONFIGURE_DEPENDS tools/plot/*.py)
install(FILES ${THEO_PLOT_SCRIPTS} DESTINATION ${THEO_PLOT_INSTALL_DIR})

# bench/: benchmark programs (not run by ctest; see bench/README.md).
file(GLOB THEO_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
foreach(src ${THEO_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE theo_cli_files_linked)
endforeach()

# tests/: Catch2 v2, each TEST_CASE registered with ctest.
enable_testing()
include(Catch)
file(GLOB THEO_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
add_executable(theo_tests ${THEO_TEST_SOURCES})
target_link_libraries(theo_tests PRIVATE theo_cli_files_linked Catch2::Catch2)
target_compile_definitions(theo_tests PRIVATE
  THEO_SOURCE_DIR="${CMAKE_SOURCE_DIR}" THEO_BINARY="$<TARGET_FILE:theo>")
add_dependencies(theo_tests theo)
catch_discover_tests(theo_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# Script tests (h5py, h5dump, plots) run under Debian's Python.
file(GLOB THEO_SCRIPT_TESTS CONFIGURE_DEPENDS tests/test_*.py)
foreach(script ${THEO_SCRIPT_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME script.${name} COMMAND /usr/bin/python3 ${script}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(script.${name} PROPERTIES ENVIRONMENT
    "THEO_BINARY=$<TARGET_FILE:theo>;THEO_SOURCE_DIR=${CMAKE_SOURCE_DIR};THEO_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()

# MPI tests: 2 and 3 ranks on this machine, bit for bit against one process (tests/mpi/).
if(THEO_WITH_MPI)
  foreach(name test_sweep_mpi test_optimize_mpi)
    add_test(NAME script.${name} COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/mpi/${name}.py
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(script.${name} PROPERTIES ENVIRONMENT
      "THEO_BINARY=$<TARGET_FILE:theo>;THEO_SOURCE_DIR=${CMAKE_SOURCE_DIR};THEO_MPIEXEC=${MPIEXEC_EXECUTABLE}")
  endforeach()
endif()
