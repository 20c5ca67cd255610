#pragma once
/// The optimization results file of `theo optimize` (one HDF5 file, SI units with `units` and
/// `description` on every dataset, provenance on the root like every THEO file):
///   /                    attributes: creator, file_kind = "optimization", format_version, engine
///                        version, study text, resolved study, overrides, created_utc, objective,
///                        algorithm, target_fraction, options_given, threads, seed_source,
///                        trajectories, wall_time_s, best_run (-1: none), best_feasible,
///                        global_algorithm and seed; under
///                        MPI also mpi_ranks and mpi_hosts (one line per rank)
///   /evaluations/<col>   every trajectory flown, in a deterministic order (seed sweep cases first,
///                        then run by run in solver order): run (-1 for the seed sweep), iteration,
///                        gradient (1: a finite-difference neighbour), each variable, then every
///                        burnout-record column; chunked, shuffle + deflate, like /cases
///   /runs/<col>          one row per run (integer combination x seed): run, each variable's seed
///                        and final value, termination code, feasible, violation, objective,
///                        trajectories; /runs attributes name the termination codes
///   /runs/run_<k>/history/<col>   the run's solver calls (a global search: its generations, each
///                        one's best point so far): iteration, each variable, objective (scaled,
///                        as the solver saw it), violation, defined; group attributes method
///                        ("slsqp", "cmaes", ...), seed_origin, termination, message (why it stopped)
///   /best                the best design re-flown with its full history (a `theo fly` group),
///                        attributes run and one per variable
///   /certificate         only when no design met every constraint (best_feasible 0): at /best (the
///                        least-violation design), attributes relaxed_limits (the violated [limits] keys,
///                        one per line; "" when none is: the targets or bounds bind), trajectories;
///                        /certificate/constraints/<col>: each constraint's name, excess and state;
///                        /certificate/relaxation/<col>: one row per relaxation run (limit_index
///                        into relaxed_limits, factor, limit in SI, study_limit in SI, start run,
///                        termination, feasible, violation, objective, trajectories, chosen (1: the
///                        best run of its limit and factor, the curve's point), each continuous
///                        variable at its best point)
///                        (engine/optimize/limit_relaxation.hpp). Its flights are not in /evaluations.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/flight/flight_history.hpp"
#include "engine/flight/flight_result.hpp"
#include "engine/optimize/limit_relaxation.hpp"
#include "engine/optimize/nlp_solver.hpp"
#include "io/study/study.hpp"

namespace theo {

inline constexpr std::int64_t kOptimizeFormatVersion = 1;

struct OptimizationVariable {
  std::string key, units;
  bool integer = false;  ///< enumerated (fixed within a run) rather than optimized
};

struct OptimizationRun {
  std::string method;                  ///< the local solver ("slsqp") or the global search ("cmaes")
  std::vector<double> integer_values;  ///< this run's combination, in integer-variable order
  std::string seed_origin;             ///< "study", "seed sweep case 12", "results.h5 row 345"
  std::vector<double> x0;              ///< continuous variables at the seed
  NlpSummary summary;
  std::vector<FlightResult> flights;   ///< aligned with summary.evaluated
  double objective = 0.0;              ///< the objective quantity at summary.x, own units
};

/// A flight of the seed sweep: every variable (continuous then integer) and its record.
struct SeedSweepFlight {
  std::vector<double> variables;
  FlightResult result;
};

/// One relaxation run of a certificate: the local solve with one limit multiplied by `factor`,
/// from the final point of run `start` (its flights are counted, not kept).
struct RelaxationRun {
  RelaxedLimit limit_kind = RelaxedLimit::dynamic_pressure;
  double factor = 1.0;
  double study_limit = 0.0;  ///< the study's value of the limit [SI]
  double limit = 0.0;     ///< the relaxed limit [SI: Pa, rad, Pa rad]
  std::size_t start = 0;  ///< the run of the record whose final point seeded it
  OptimizationRun run;    ///< summary.feasible: meets everything under the relaxed limit
  /// The point of the curve: the best run (better_run) of its limit and factor.
  bool chosen = false;
};

/// What an optimization reports when no design met every constraint (issue 26 §3).
struct OptimizationCertificate {
  std::vector<ConstraintState> constraints;  ///< at the least-violation design (/best)
  std::vector<RelaxedLimit> relaxed_limits;  ///< violated_limits there; empty: the targets or bounds bind
  std::vector<RelaxationRun> relaxation;     ///< by limit, then factor, then start
};

struct OptimizationRecord {
  std::vector<OptimizationVariable> variables;  ///< continuous first, then integer
  std::string objective, algorithm, options_given, seed_source;
  std::string global_algorithm = "none";  ///< the global search before the local runs ("none": seeds go straight to them)
  std::uint64_t seed = 0;                 ///< the global searches' random streams (GlobalSearchOptions::seed)
  double target_fraction = 0.0;
  int threads = 1;           ///< oneTBB threads (per rank under MPI)
  int mpi_ranks = 0;         ///< MPI ranks of the run; 0: one process (no mpi_* attributes)
  std::string mpi_hosts;     ///< one line per rank: host, threads, tasks done
  double wall_time_s = 0.0;
  std::vector<SeedSweepFlight> seed_sweep;
  std::vector<OptimizationRun> runs;
  std::optional<std::size_t> best_run;
  /// The verdict on best_result (FlightDesignProblem::meets_everything): on target, within the
  /// limits and bounds as every command judges them.
  bool best_feasible = false;
  FlightHistory best_history;
  FlightResult best_result;
  std::optional<OptimizationCertificate> certificate;  ///< only when best_feasible is false
};

/// Whether `a` is a better answer than `b`: a flight that reached burnout first, then a feasible
/// one, then the better objective by `sense` (feasible) or the smaller violation (infeasible). The
/// one rule that picks the best run of a record and each point of a certificate's curve.
bool better_run(const OptimizationRun& a, const OptimizationRun& b, ObjectiveSense sense);

/// Marks each relaxation run of `certificate` that is the best (better_run) of its limit and factor.
void choose_curve_points(OptimizationCertificate& certificate, ObjectiveSense sense);

/// Total trajectories in the record (seed sweep + every run's evaluations; the certificate's are
/// its own attribute).
std::size_t trajectory_count(const OptimizationRecord& record);

/// Writes `record` to a new HDF5 file at `path`. Callers write to an AtomicOutput's temp_path()
/// and commit it, so a reader never sees half a file and an existing one is replaced only when the
/// new one is complete (io/files/atomic_output.hpp).
void write_optimization_file(const std::filesystem::path& path, const Study& study, const OptimizationRecord& record);

}  // namespace theo
