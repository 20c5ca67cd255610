#pragma once
/// `theo export OPTIMUM.h5 --csv runs.csv [--best]`: an optimization file (io/results/optimize_file.hpp)
/// as CSV, numbers exact (engine/core/number_text.hpp):
///   (default) one row per run: run, seed_origin (where its seed came from), then every /runs
///             column in the file's order: each continuous variable's seed (seed.<key>), each
///             variable's final value (the integer ones: the run's combination), termination,
///             feasible, violation, objective, trajectories
///   --best    one row: the best run, each variable's value (continuous, then integer), then the
///             best design's whole burnout record (/best/result)
/// Variables in study units (deg/s, kg), the record in SI. Part of `theo export` (tools/cli/cmd_sweep.cpp).
#include "io/files/atomic_output.hpp"
#include "io/hdf5/hdf5.hpp"
#include "tools/cli/cmd_sweep.hpp"

namespace theo::cli {

/// Writes the CSV `a` asks of the optimization file `f` to `csv` and commits it; ConfigError when
/// `a` names a sweep's selection (--successful, --within-limits, --top) or, with --best, the file
/// has no best design.
int export_optimization(const ExportArgs& a, const hdf5::File& f, AtomicOutput& csv);

}  // namespace theo::cli
