#pragma once
/// Start and end of the HDF5 library in a program (the `theo` CLI).
///
/// Why: HDF5 1.10.8 (Debian 12) frees a file whose H5Fclose failed (e.g. "No space left on
/// device" while flushing) but leaves it in its identifier table (HDFFV-11052, fixed in 1.14);
/// terminating the library at exit then dereferences it and the process dies with SIGSEGV after
/// having reported the error. So the program terminates the library itself, and not after a
/// failed file close: every THEO file is closed by RAII before main returns, so nothing is lost.
namespace theo::hdf5 {

/// Call first in main, before any other HDF5 call: no atexit termination (H5dont_atexit).
void defer_hdf5_termination();
/// Called by Handle::close when a close fails (the one closing a file may be any handle of it):
/// the library state is then unsafe to terminate.
void record_failed_close() noexcept;
/// Call at the end of main: terminates the library (H5close) unless a close failed.
void terminate_hdf5() noexcept;

}  // namespace theo::hdf5
