#include "io/hdf5/hdf5_library.hpp"

#include <hdf5.h>

#include <atomic>

namespace theo::hdf5 {

namespace {
std::atomic<bool> g_close_failed{false};
}

void defer_hdf5_termination() { H5dont_atexit(); }

void record_failed_close() noexcept { g_close_failed.store(true); }

void terminate_hdf5() noexcept {
  if (!g_close_failed.load()) H5close();
}

}  // namespace theo::hdf5
