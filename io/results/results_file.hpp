#pragma once
/// What every THEO results file records at its root (io/results/flight_output.hpp's
/// write_provenance, and file_kind): which kind of file it is, and the study its flights flew. The
/// commands that take "a results file" (`theo fly --from`, `theo plot`, `theo export`) tell the
/// kinds apart here and rebuild the study from it, whatever the kind.
#include <string>

#include "io/hdf5/hdf5.hpp"
#include "io/study/study.hpp"

namespace theo {

/// The kind of an HDF5 file, from its root attributes creator and file_kind and its groups.
enum class ResultsKind {
  foreign,       ///< no creator = "THEO": not a THEO file
  flight,        ///< `theo fly -o`: no file_kind, a /flight group
  sweep,         ///< `theo sweep` (io/results/sweep_file.hpp): file_kind "sweep"
  optimization,  ///< `theo optimize` (io/results/optimize_file.hpp): file_kind "optimization"
  unknown,       ///< a THEO file of none of these kinds
};

ResultsKind results_kind(const hdf5::File& file);

/// Opens `path` read-only; ConfigError "<path>: not a THEO <expected>: cannot open it as HDF5
/// (<HDF5's reason>)" when it is not an HDF5 file.
hdf5::File open_results_file(const std::string& path, const std::string& expected);

/// Rebuilds the study a THEO results file recorded (a sweep's, an optimization's, a flight's) from
/// its resolved_study attribute (bases merged, overrides applied: what was flown), with its
/// study_text and overrides as provenance; a sweep's axes in the order of its /grid.
Study recorded_study(const hdf5::File& file);

}  // namespace theo
