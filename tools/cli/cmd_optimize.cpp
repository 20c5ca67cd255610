/// `theo optimize STUDY.toml -o optimum.h5 [--seeds results.h5] [--top K] [--study-seed] [--threads N]
///                [--overwrite] [--set ...]`
/// Seeds (first that applies): --study-seed (the study's own values), --seeds FILE (its best K
/// cases), the study's [optimize.seed_sweep] (run first, its best K cases), the study's values.
/// The seed sweep's blocks of cases and the runs (one per seed) are independent tasks, spread over
/// the MPI ranks under mpirun (tools/run/task_ranks.hpp) or run in parallel here; each gradient's
/// finite-difference flights are pieces of their run, flown by ranks without a run of their own. SIGINT/SIGTERM:
/// no task starts, running optimizations stop at their next trajectory, the file is written with
/// those runs "interrupted" (not when the seed sweep was cut short: then nothing), exit 130.
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"
#include "engine/core/units.hpp"
#include "engine/flight/flight.hpp"
#include "engine/optimize/seed_ranking.hpp"
#include "engine/flight/flight_result_columns.hpp"
#include "io/files/atomic_output.hpp"
#include "io/results/optimize_file.hpp"
#include "io/study/optimize_spec.hpp"
#include "tools/run/optimize_tasks.hpp"
#include "io/results/sweep_file.hpp"
#include "tools/cli/cli_commands.hpp"
#include "tools/cli/cli_format.hpp"
#include "tools/cli/cli_interrupt.hpp"
#include "tools/cli/cli_progress.hpp"
#include "tools/run/task_ranks.hpp"

namespace theo::cli {

namespace {

/// Cases per task of the seed sweep (a block one rank flies; 240 cases: 4 blocks), and per
/// oneTBB task within a block: small, because seed sweeps are small.
constexpr std::uint64_t kSeedSweepTaskCases = 64;
constexpr std::size_t kSeedSweepChunkCases = 16;

struct OptimizeArgs {
  std::string study, output, seeds_file;
  std::vector<std::string> sets;
  std::size_t top = 0;  ///< 0: the study's optimize.seeds
  bool study_seed = false, overwrite = false;
  int threads = 0;
  double spread_min_ms = run::kDefaultMinSpread_s * 1e3;  ///< --spread-min-ms (run::TaskRanks::share)
};

/// One integer combination: its fixed values and the design problem over the continuous variables.
struct Combination {
  std::vector<double> integer_values;
  std::unique_ptr<FlightDesignProblem> problem;
};

struct Seed {
  std::size_t combination = 0;
  std::vector<double> x;
  std::string origin;
};

std::string combination_text(const OptimizeSpec& spec, const std::vector<double>& values) {
  std::string s;
  for (std::size_t j = 0; j < values.size(); ++j) {
    s += (s.empty() ? "" : ", ") + spec.integers[j].parameter.key + " = " + number_text(values[j]);
  }
  return s;
}

std::vector<double> study_values(const OptimizeSpec& spec, const FlightConfig& config) {
  std::vector<double> x;
  for (const DesignVariable& v : spec.design.variables) x.push_back(v.parameter.value_in(config));
  return x;
}

SeedCandidate candidate(std::uint64_t row, const FlightResult& r) {
  return {row, r.status == FlightStatus::Burnout, r.normalized_miss, r.limits_ok(), r.glow_kg};
}

/// Flies one block of seed-sweep cases (a task on any rank): its flights in case order, fewer
/// when `stop` was raised.
run::TaskBytes fly_seed_sweep_block(const OptimizeSpec& spec, const std::vector<Combination>& combos,
                               const run::TaskBytes& input, const std::atomic<bool>* stop) {
  const run::SeedSweepTask task = run::decode_seed_sweep_task(input);
  std::vector<FlightResult> results;
  SweepRunOptions opt;
  opt.begin = task.begin;
  opt.end = task.end;
  opt.chunk_cases = kSeedSweepChunkCases;
  opt.stop = stop;
  run_sweep(combos.at(task.combination).problem->base(), spec.seed_sweep->grid, spec.seed_sweep->configure, opt,
            [&](const SweepBlock& b) { results.insert(results.end(), b.results.begin(), b.results.end()); });
  return run::encode_flights(results);
}

/// Runs the seed sweep on each combination (in memory, recorded; its blocks are tasks flown by
/// `fly_block`), returns its best `top` cases; empty when interrupted before every case was flown.
std::optional<std::vector<Seed>> seeds_from_sweep(const OptimizeSpec& spec, const std::vector<Combination>& combos,
                                                  std::size_t top, OptimizationRecord& rec, run::TaskRanks& tasks,
                                                  const run::TaskWork& fly_block) {
  const SweepGrid& grid = spec.seed_sweep->grid;
  std::cout << "seed sweep: " << grid.case_count() << " cases x " << combos.size() << " combination(s)\n"
            << grid.describe();
  std::cout.flush();
  std::vector<run::SeedSweepTask> blocks;
  std::vector<run::TaskBytes> inputs;
  for (std::uint64_t k = 0; k < combos.size(); ++k) {
    for (std::uint64_t b = 0; b < grid.case_count(); b += kSeedSweepTaskCases) {
      blocks.push_back({k, b, std::min(grid.case_count(), b + kSeedSweepTaskCases)});
      inputs.push_back(run::encode_seed_sweep_task(blocks.back()));
    }
  }
  std::vector<std::vector<FlightResult>> flown(blocks.size());
  tasks.lead("seed sweep blocks", inputs, fly_block, {}, interrupt_flag(),
             [&](std::size_t i, run::TaskBytes out) { flown[i] = run::decode_flights(out); });
  std::uint64_t cases = 0;
  for (const auto& f : flown) cases += f.size();
  if (cases < grid.case_count() * combos.size()) {
    std::cout << "interrupted during the seed sweep (" << cases << " of " << grid.case_count() * combos.size()
              << " cases flown), before any optimization: nothing written\n";
    return std::nullopt;
  }
  std::vector<Seed> seeds;
  for (std::size_t k = 0; k < combos.size(); ++k) {
    const FlightConfig& base = combos[k].problem->base();
    std::vector<FlightResult> results;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      if (blocks[i].combination == k) results.insert(results.end(), flown[i].begin(), flown[i].end());
    }
    std::vector<SeedCandidate> cands;
    std::size_t successes = 0;
    for (std::uint64_t i = 0; i < results.size(); ++i) {
      const FlightConfig cfg = case_config(base, grid, spec.seed_sweep->configure, i);
      std::vector<double> vars = study_values(spec, cfg);
      vars.insert(vars.end(), combos[k].integer_values.begin(), combos[k].integer_values.end());
      rec.seed_sweep.push_back({vars, results[i]});
      cands.push_back(candidate(i, results[i]));
      successes += results[i].target_class == TargetClass::Success;
    }
    const std::size_t first_row = rec.seed_sweep.size() - results.size();
    for (std::uint64_t row : best_seed_rows(cands, top)) {
      const auto& vars = rec.seed_sweep[first_row + row].variables;
      seeds.push_back({k, std::vector<double>(vars.begin(), vars.begin() + long(spec.design.variables.size())),
                       "seed sweep case " + std::to_string(row)});
    }
    std::cout << "  " << (combos[k].integer_values.empty() ? "" : combination_text(spec, combos[k].integer_values) + ": ")
              << successes << " successful of " << results.size() << "; best " << std::min(top, cands.size())
              << " cases seed the optimizer\n";
  }
  return seeds;
}

/// The best `top` rows of a sweep file per combination (rows whose integer columns match it).
std::vector<Seed> seeds_from_file(const std::string& path, const OptimizeSpec& spec,
                                  const std::vector<Combination>& combos, std::size_t top) {
  hdf5::File f = hdf5::File::open(path, hdf5::FileMode::read_only);
  require_sweep_file(f, path + ": --seeds");
  const std::vector<std::string> names = sweep_column_names(f);
  const auto has = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  std::vector<std::string> wanted{"status", "normalized_miss", "glow_kg", "dynamic_pressure_ok", "alpha_ok", "q_alpha_ok"};
  std::vector<std::string> missing;
  for (const DesignVariable& v : spec.design.variables) (has(v.parameter.key) ? wanted : missing).push_back(v.parameter.key);
  for (const auto& v : spec.integers) {
    if (has(v.parameter.key)) wanted.push_back(v.parameter.key);
  }
  const SweepRows rows = read_sweep_rows(f, wanted, 0, sweep_row_count(f));
  if (!missing.empty()) {
    std::string m;
    for (const auto& k : missing) m += " " + k;
    std::cout << "--seeds " << path << ": no column for" << m << ": those start at the study's values\n";
  }
  if (f.contains("grid")) {  // swept there, fixed here: the seed takes the study's value
    std::istringstream order(hdf5::Group::open(f, "grid").attribute<std::string>("axis_order"));
    std::string axis, held;
    while (std::getline(order, axis)) {
      bool variable = false;
      for (const DesignVariable& v : spec.design.variables) variable = variable || v.parameter.key == axis;
      for (const auto& v : spec.integers) variable = variable || v.parameter.key == axis;
      if (!variable) held += " " + axis;
    }
    if (!held.empty()) std::cout << "--seeds " << path << ": axes not optimized here, held at the study's values:" << held << "\n";
  }
  std::vector<Seed> seeds;
  for (std::size_t k = 0; k < combos.size(); ++k) {
    std::vector<SeedCandidate> cands;
    for (std::uint64_t i = 0; i < rows.rows(); ++i) {
      bool match = true;
      for (std::size_t j = 0; j < spec.integers.size(); ++j) {
        if (has(spec.integers[j].parameter.key)) {
          match = match && rows.column(spec.integers[j].parameter.key)[i] == combos[k].integer_values[j];
        }
      }
      if (!match) continue;
      const auto v = [&](const char* n) { return rows.column(n)[i]; };
      cands.push_back({i, v("status") == 0, v("normalized_miss"),
                       v("dynamic_pressure_ok") != 0 && v("alpha_ok") != 0 && v("q_alpha_ok") != 0, v("glow_kg")});
    }
    const std::vector<double> at_study = study_values(spec, combos[k].problem->base());
    for (std::uint64_t row : best_seed_rows(cands, top)) {
      Seed s{k, at_study, path + " row " + std::to_string(row)};
      for (std::size_t i = 0; i < spec.design.variables.size(); ++i) {
        const DesignVariable& dv = spec.design.variables[i];
        if (has(dv.parameter.key)) s.x[i] = std::clamp(rows.column(dv.parameter.key)[row], dv.min, dv.max);
      }
      seeds.push_back(std::move(s));
    }
  }
  if (seeds.empty()) throw ConfigError(path + ": --seeds: no case reached burnout (for any combination)");
  return seeds;
}

/// One finite-difference flight (a piece of a run, on any rank): the input is a run::RunTask's bytes
/// (combination, design point), the output the flight's (run::encode_flights of one).
run::TaskBytes fly_design_point(const std::vector<Combination>& combos, const run::TaskBytes& input) {
  const run::RunTask point = run::decode_run_task(input);
  return run::encode_flights({fly(combos.at(point.combination).problem->config_at(point.x0))});
}

/// One run (a task on any rank): the solve from its seed, its flights and objective; each
/// gradient's neighbours are shared out through `tasks` (fly_design_point). Ends `interrupted` at
/// its next trajectory once `stop` is raised.
run::TaskBytes optimize_from_seed(const OptimizeSpec& spec, const std::vector<Combination>& combos, run::TaskRanks& tasks,
                             double min_spread_s, const run::TaskBytes& input, const std::atomic<bool>* stop) {
  const run::RunTask task = run::decode_run_task(input);
  const FlightDesignProblem& problem = *combos.at(task.combination).problem;
  NlpOptions options = spec.solver;
  options.stop = stop;
  NlpProblem nlp = problem.nlp();
  nlp.evaluate_batch = [&](const std::vector<std::vector<double>>& xs) {
    std::vector<run::TaskBytes> points;
    for (const auto& x : xs) points.push_back(run::encode_run_task({task.combination, x}));
    const std::vector<run::TaskBytes> flown = tasks.share(points, min_spread_s);
    std::vector<NlpValues> values;
    for (std::size_t i = 0; i < xs.size(); ++i) values.push_back(problem.record(xs[i], run::decode_flights(flown[i]).at(0)));
    return values;
  };
  OptimizationRun run;
  run.summary = make_nlp_solver(options)->solve(nlp, task.x0);
  for (const NlpEvaluation& e : run.summary.evaluated) run.flights.push_back(problem.result_at(e.x));
  run.objective = run.summary.evaluated.empty() ? NAN
                                                : problem.objective_value(run.summary.x, problem.result_at(run.summary.x));
  return run::encode_run_outcome(run);
}

/// A run interrupted before it started: its seed, no trajectory.
NlpSummary not_started(const std::vector<double>& x0) {
  NlpSummary s;
  s.termination = NlpTermination::Interrupted;
  s.message = "interrupted before it started";
  s.x = x0;
  s.values.defined = false;
  s.violation = INFINITY;
  return s;
}

/// Best run: feasible with the best objective, else the smallest violation.
std::optional<std::size_t> best_run(const std::vector<OptimizationRun>& runs, ObjectiveSense sense) {
  std::optional<std::size_t> best;
  const auto better = [&](const OptimizationRun& a, const OptimizationRun& b) {
    if (a.summary.feasible != b.summary.feasible) return a.summary.feasible;
    if (!a.summary.feasible) return a.summary.violation < b.summary.violation;
    return sense == ObjectiveSense::Maximize ? a.objective > b.objective : a.objective < b.objective;
  };
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (!runs[r].summary.values.defined) continue;  // seed undefined, or interrupted before a flight
    if (!best || better(runs[r], runs[*best])) best = r;
  }
  return best;
}

std::string margin_text(double value, double limit) { return fixed(100.0 * (1.0 - value / limit), 3) + " %"; }

void print_result(const OptimizeSpec& spec, const OptimizationRecord& rec, const FlightConfig& base) {
  const double deg = units::kDegPerRad;
  Table runs;
  runs.row("run", "seed", "combination", "status", "feasible", "objective", "violation", "trajectories", "why");
  for (std::size_t r = 0; r < rec.runs.size(); ++r) {
    const OptimizationRun& run = rec.runs[r];
    runs.row(std::to_string(r), run.seed_origin, run.integer_values.empty() ? "-" : combination_text(spec, run.integer_values),
             to_string(run.summary.termination), run.summary.feasible ? "yes" : "no", fixed(run.objective, 1),
             fixed(run.summary.violation, 4), std::to_string(run.summary.evaluations), run.summary.message);
  }
  runs.print(std::cout);
  if (!rec.best_run) {
    std::cout << "no run produced a flight that reaches burnout: no design to report\n";
    return;
  }
  const OptimizationRun& best = rec.runs[*rec.best_run];
  const FlightResult& r = rec.best_result;
  std::cout << "\n" << (best.summary.feasible ? "optimum" : "INFEASIBLE: closest miss") << " (run " << *rec.best_run
            << ", " << best.seed_origin << ", " << to_string(best.summary.termination) << ")\n";
  Table v;
  v.row("variable", "value", "units", "min", "max", "seed");
  for (std::size_t i = 0; i < spec.design.variables.size(); ++i) {
    const DesignVariable& dv = spec.design.variables[i];
    const bool at_bound = best.summary.x[i] <= dv.min || best.summary.x[i] >= dv.max;
    v.row(dv.parameter.key, number_text(best.summary.x[i]) + (at_bound ? " (at bound)" : ""), dv.parameter.units,
          number_text(dv.min), number_text(dv.max), number_text(best.x0[i]));
  }
  for (std::size_t j = 0; j < spec.integers.size(); ++j) {
    v.row(spec.integers[j].parameter.key, number_text(best.integer_values[j]), spec.integers[j].parameter.units,
          "-", "-", "enumerated");
  }
  v.print(std::cout);
  const SuccessTolerances& tol = base.tolerances;
  const double f = spec.design.target_fraction;
  Table t;
  t.row("quantity", "value", "target / limit", "miss or margin", "required");
  t.row("GLOW [kg]", fixed(r.glow_kg, 0), "-", "-", "-");
  t.row("altitude [m]", fixed(r.altitude_m, 1), fixed(r.target_altitude_m, 1), fixed(r.altitude_miss_m, 2),
        "|miss| <= " + fixed(f * tol.altitude_fraction * r.target_altitude_m, 2));
  t.row("inertial speed [m/s]", fixed(r.inertial_speed_m_s, 3), fixed(r.target_speed_m_s, 3),
        fixed(r.speed_miss_m_s, 4), "|miss| <= " + fixed(f * tol.velocity_fraction * r.target_speed_m_s, 4));
  t.row("inertial FPA [deg]", fixed(r.inertial_fpa_rad * deg, 5), "0", fixed(r.fpa_miss_rad * deg, 5),
        "|miss| <= " + fixed(f * tol.flight_path_angle_rad * deg, 5));
  const StructuralLimits& lim = base.limits;
  t.row("max q [Pa]", fixed(r.max_dynamic_pressure_pa, 0), fixed(lim.max_dynamic_pressure_pa, 0),
        margin_text(r.max_dynamic_pressure_pa, lim.max_dynamic_pressure_pa), "margin >= 0");
  t.row("max alpha below " + fixed(lim.angle_of_attack_ceiling_m / 1000, 0) + " km [deg]", fixed(r.max_alpha_rad * deg, 3),
        fixed(lim.max_angle_of_attack_rad * deg, 3), margin_text(r.max_alpha_rad, lim.max_angle_of_attack_rad), "margin >= 0");
  t.row("max q*alpha [Pa rad]", fixed(r.max_q_alpha_pa_rad, 1), fixed(lim.max_q_alpha_pa_rad, 1),
        margin_text(r.max_q_alpha_pa_rad, lim.max_q_alpha_pa_rad), "margin >= 0");
  for (const ResultBound& b : spec.design.constraints) {
    for (const ResultColumn& c : result_columns()) {
      if (b.column != c.name) continue;
      const double val = c.get(r);
      t.row(b.column + " [" + c.units + "]", number_text(val),
            (std::isfinite(b.min) ? ">= " + number_text(b.min) : std::string()) +
                (std::isfinite(b.max) ? " <= " + number_text(b.max) : std::string()),
            std::isfinite(b.min) ? number_text(val - b.min) : number_text(b.max - val), "margin >= 0");
    }
  }
  t.print(std::cout);
}

/// The integer combinations of `spec`, each with its design problem (every rank builds the same).
std::vector<Combination> combinations(const Study& st, const OptimizeSpec& spec) {
  std::vector<Combination> combos;
  for (std::size_t k = 0; k < spec.combination_count(); ++k) {
    Combination c{spec.combination(k), nullptr};
    FlightConfig base = st.flight;
    for (std::size_t j = 0; j < c.integer_values.size(); ++j) spec.integers[j].parameter.apply(base, c.integer_values[j]);
    c.problem = std::make_unique<FlightDesignProblem>(std::move(base), spec.design);
    combos.push_back(std::move(c));
  }
  return combos;
}

/// The record's description of the problem and the command (filled with runs later).
OptimizationRecord new_record(const OptimizeArgs& a, const OptimizeSpec& spec, int threads) {
  OptimizationRecord rec;
  for (const DesignVariable& v : spec.design.variables) rec.variables.push_back({v.parameter.key, v.parameter.units, false});
  for (const auto& v : spec.integers) rec.variables.push_back({v.parameter.key, v.parameter.units, true});
  rec.objective = to_string(spec.design.objective);
  rec.algorithm = spec.solver.algorithm;
  rec.target_fraction = spec.design.target_fraction;
  rec.threads = threads;
  std::ostringstream given;
  given << "study=" << a.study << " output=" << a.output;
  if (!a.seeds_file.empty()) given << " --seeds " << a.seeds_file;
  if (a.top > 0) given << " --top " << a.top;
  if (a.study_seed) given << " --study-seed";
  if (a.threads > 0) given << " --threads " << a.threads;
  if (a.spread_min_ms != OptimizeArgs{}.spread_min_ms) given << " --spread-min-ms " << number_text(a.spread_min_ms);
  for (const auto& s : a.sets) given << " --set " << s;
  rec.options_given = given.str();
  return rec;
}

int run_optimize_command(const OptimizeArgs& a, run::TaskRanks* ranks) {
  const auto t0 = std::chrono::steady_clock::now();
  const Study st = load_study(a.study, a.sets);
  const OptimizeSpec spec = read_optimize_spec(st);
  const bool distributed = ranks && ranks->size() > 1;
  const int threads = a.threads > 0 ? a.threads : oneapi::tbb::info::default_concurrency();
  const bool seed_sweep = !a.study_seed && a.seeds_file.empty() && spec.seed_sweep;
  const std::atomic<bool>* stop = interrupt_flag();
  std::vector<Combination> combos;
  run::LocalTasks here;
  run::TaskRanks& tasks = distributed ? *ranks : here;
  const run::TaskWork fly_block = [&](std::size_t, const run::TaskBytes& in, const std::atomic<bool>* halt) {
    return fly_seed_sweep_block(spec, combos, in, halt);
  };
  const run::TaskWork optimize_run = [&](std::size_t, const run::TaskBytes& in, const std::atomic<bool>* halt) {
    return optimize_from_seed(spec, combos, tasks, a.spread_min_ms * 1e-3, in, halt);
  };
  const run::PieceWork fly_point = [&](const run::TaskBytes& in) { return fly_design_point(combos, in); };
  if (distributed && ranks->rank() != 0) {  // does what rank 0 hands out: the same phases in the same order
    const InterruptHandlers handlers;
    oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, threads);
    combos = combinations(st, spec);
    const int rc = seed_sweep ? ranks->follow(fly_block, {}, stop) : 0;
    return rc != 0 ? rc : ranks->follow(optimize_run, fly_point, stop);
  }
  // Checked and locked before flying (io/files/atomic_output.hpp); the file is written only at the end.
  AtomicOutput output(a.output, {a.overwrite, {a.study, a.seeds_file}, "-o"});
  oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, threads);
  const std::size_t top = a.top > 0 ? a.top : spec.seeds;
  combos = combinations(st, spec);

  OptimizationRecord rec = new_record(a, spec, threads);
  std::cout << "optimize study " << st.name << " (" << st.file.string() << "): " << rec.objective << ", "
            << spec.design.variables.size() << " continuous variable(s), " << combos.size()
            << " integer combination(s), algorithm " << spec.solver.algorithm << ", "
            << (distributed ? "ranks " + std::to_string(tasks.size()) + " (MPI), " : std::string()) << "threads "
            << threads << (distributed ? " per rank" : "") << "\n";
  std::optional<InterruptHandlers> handlers(std::in_place);
  std::vector<Seed> seeds;
  if (seed_sweep) {
    rec.seed_source = "seed sweep";
    auto swept = seeds_from_sweep(spec, combos, top, rec, tasks, fly_block);
    if (!swept) return 130;  // interrupted: nothing written (the AtomicOutput removes its temporary file)
    seeds = std::move(*swept);
  } else if (!a.seeds_file.empty()) {
    rec.seed_source = "file " + a.seeds_file;
    seeds = seeds_from_file(a.seeds_file, spec, combos, top);
  } else {
    rec.seed_source = "study";
    for (std::size_t k = 0; k < combos.size(); ++k) seeds.push_back({k, study_values(spec, combos[k].problem->base()), "study"});
  }
  if (seeds.empty()) throw ConfigError(st.file.string() + ": optimize.seed_sweep: no case reached burnout: widen the sweep");
  std::cout << "optimizing " << seeds.size() << " seed(s), up to " << spec.solver.max_evaluations
            << " trajectories each\n";
  std::cout.flush();

  rec.runs.resize(seeds.size());
  std::vector<run::TaskBytes> inputs;
  std::vector<bool> ran(seeds.size(), false);
  for (std::size_t r = 0; r < seeds.size(); ++r) {
    OptimizationRun& run = rec.runs[r];
    run.integer_values = combos[seeds[r].combination].integer_values;
    run.seed_origin = seeds[r].origin;
    run.x0 = seeds[r].x;
    inputs.push_back(run::encode_run_task({seeds[r].combination, run.x0}));
  }
  std::size_t finished = 0;
  tasks.lead("runs", inputs, optimize_run, fly_point, stop, [&](std::size_t r, run::TaskBytes out) {
    OptimizationRun& run = rec.runs[r];
    run::decode_run_outcome(out, run);
    ran[r] = true;
    std::cerr << "  run " << r << " done (" << ++finished << "/" << seeds.size() << "): "
              << to_string(run.summary.termination) << ", " << run.summary.evaluations << " trajectories\n";
  });
  handlers.reset();  // as the sweep: a second Ctrl-C while writing ends the process (the next writer removes the temporary)
  bool interrupted = false;  // some run was cut short (a signal after the last run finished cuts none)
  for (std::size_t r = 0; r < seeds.size(); ++r) {
    if (!ran[r]) {
      rec.runs[r].summary = not_started(rec.runs[r].x0);
      rec.runs[r].objective = NAN;
    }
    interrupted = interrupted || rec.runs[r].summary.termination == NlpTermination::Interrupted;
  }

  rec.best_run = best_run(rec.runs, spec.design.objective.sense);
  if (rec.best_run) {
    const OptimizationRun& best = rec.runs[*rec.best_run];
    const FlightDesignProblem& problem = *combos[seeds[*rec.best_run].combination].problem;
    rec.best_history.interval_s = st.history_interval_s;
    rec.best_result = fly(problem.config_at(best.summary.x), &rec.best_history);
  }
  if (distributed) {
    rec.mpi_ranks = tasks.size();
    rec.mpi_hosts = tasks.hosts();
  }
  rec.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_optimization_file(output.temp_path(), st, rec);
  output.commit();
  std::cout << "\n";
  print_result(spec, rec, rec.best_run ? combos[seeds[*rec.best_run].combination].problem->base() : st.flight);
  std::cout << "flew " << trajectory_count(rec) << " trajectories in " << format_duration(rec.wall_time_s) << " ("
            << fixed(rec.wall_time_s, 2) << " s) on "
            << (distributed ? std::to_string(tasks.size()) + " ranks x " : std::string()) << threads << " thread(s)\n";
  tasks.print_summary(std::cout);
  std::cout << "results: " << a.output << " (/evaluations every trajectory, /runs per-seed history and stop reason, "
            << "/best the best design re-flown)\n";
  if (interrupted) {
    std::cout << "interrupted: runs that had not finished are recorded with termination \"interrupted\" "
                 "(the best point each reached); run the same command again (--overwrite) for the complete result\n";
    return 130;
  }
  return 0;
}

}  // namespace

void register_optimize(CLI::App& app, Action& action, run::TaskRanks* ranks) {
  auto a = std::make_shared<OptimizeArgs>();
  CLI::App* cmd = app.add_subcommand("optimize", "Find the lightest design that reaches the target within the limits ([optimize])");
  cmd->add_option("study", a->study, "study file (TOML) with an [optimize] table")->required();
  cmd->add_option("-o,--output", a->output, "results file (HDF5)")->required();
  cmd->add_option("--seeds", a->seeds_file, "sweep results file: start from its best cases")->check(CLI::ExistingFile);
  cmd->add_option("--top", a->top, "seeds per integer combination (default: optimize.seeds)")->check(CLI::Range(1, 10000));
  cmd->add_flag("--study-seed", a->study_seed, "start from the study's own values only (skip any seed sweep)");
  cmd->add_option("--threads", a->threads, "worker threads (per MPI rank; default: all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--spread-min-ms", a->spread_min_ms,
                  "under MPI: spread a gradient's flights over idle ranks only if the part given away would "
                  "take at least this long (default 10; 0: always)")
      ->check(CLI::Range(0.0, 1.0e6));
  cmd->add_flag("--overwrite", a->overwrite, "replace an existing results file");
  cmd->add_option("--set", a->sets, "override a study value: key.path=value (repeatable)");
  cmd->callback([a, &action, ranks] { action = [a, ranks] { return run_optimize_command(*a, ranks); }; });
}

}  // namespace theo::cli
