#include <algorithm>
#include "io/results/optimize_file.hpp"

#include <cstdio>
#include <numeric>

#include "engine/flight/flight_result_columns.hpp"
#include "io/results/flight_output.hpp"
#include "io/results/sweep_file.hpp"

namespace theo {

namespace {

/// Column-major rows of one table, kept as doubles and converted to each column's type on write.
struct Rows {
  std::vector<hdf5::ColumnSpec> specs;
  std::vector<std::vector<double>> values;

  void add(hdf5::ColumnSpec spec) {
    specs.push_back(std::move(spec));
    values.emplace_back();
  }
  void write(const hdf5::Location& parent, const std::string& name) const {
    hdf5::ColumnTable table = hdf5::ColumnTable::create(parent, name, specs, sweep_chunking());
    std::vector<std::vector<std::int64_t>> ints(specs.size());
    std::vector<std::vector<std::int8_t>> flags(specs.size());
    std::vector<hdf5::ColumnData> block;
    for (std::size_t k = 0; k < specs.size(); ++k) {
      if (specs[k].type == hdf5::ElementType::int64) {
        ints[k].assign(values[k].begin(), values[k].end());
        block.emplace_back(std::span<const std::int64_t>(ints[k]));
      } else if (specs[k].type == hdf5::ElementType::int8) {
        flags[k].assign(values[k].begin(), values[k].end());
        block.emplace_back(std::span<const std::int8_t>(flags[k]));
      } else {
        block.emplace_back(std::span<const double>(values[k]));
      }
    }
    table.append(block);
  }
};

hdf5::ColumnSpec integer_column(std::string name, std::string description) {
  return {std::move(name), hdf5::ElementType::int64, "1", std::move(description)};
}

void write_evaluations(const hdf5::File& f, const OptimizationRecord& rec) {
  Rows t;
  t.add(integer_column("run", "run index (row of /runs); -1: a case of the seed sweep"));
  t.add(integer_column("iteration", "solver call of the run (seed sweep: case index)"));
  t.add({"gradient", hdf5::ElementType::int8, "1", "1: a finite-difference neighbour of the iterate"});
  for (const OptimizationVariable& v : rec.variables) {
    t.add({v.key, hdf5::ElementType::float64, v.units, (v.integer ? "enumerated variable " : "design variable ") + v.key});
  }
  const std::vector<hdf5::ColumnSpec> result_specs = result_column_specs();
  for (const hdf5::ColumnSpec& c : result_specs) t.add(c);
  const auto columns = result_columns();
  const auto push = [&](double run, double iteration, bool gradient, const std::vector<double>& vars,
                        const FlightResult& r) {
    std::size_t k = 0;
    t.values[k++].push_back(run);
    t.values[k++].push_back(iteration);
    t.values[k++].push_back(gradient ? 1.0 : 0.0);
    for (double v : vars) t.values[k++].push_back(v);
    for (const ResultColumn& c : columns) t.values[k++].push_back(c.get(r));
  };
  for (std::size_t i = 0; i < rec.seed_sweep.size(); ++i) {
    push(-1, double(i), false, rec.seed_sweep[i].variables, rec.seed_sweep[i].result);
  }
  for (std::size_t r = 0; r < rec.runs.size(); ++r) {
    const OptimizationRun& run = rec.runs[r];
    for (std::size_t e = 0; e < run.summary.evaluated.size(); ++e) {
      std::vector<double> vars = run.summary.evaluated[e].x;
      vars.insert(vars.end(), run.integer_values.begin(), run.integer_values.end());
      push(double(r), double(run.summary.evaluated[e].iteration), run.summary.evaluated[e].gradient, vars,
           run.flights[e]);
    }
  }
  t.write(f, "evaluations");
}

void write_runs(const hdf5::File& f, const OptimizationRecord& rec) {
  const std::size_t n_cont = rec.runs.empty() ? 0 : rec.runs.front().x0.size();
  Rows t;
  t.add(integer_column("run", "run index"));
  for (std::size_t i = 0; i < n_cont; ++i) {
    t.add({"seed." + rec.variables[i].key, hdf5::ElementType::float64, rec.variables[i].units, "value at the seed"});
  }
  for (const OptimizationVariable& v : rec.variables) {
    t.add({v.key, hdf5::ElementType::float64, v.units, v.integer ? "enumerated value of the run" : "value at the run's best point"});
  }
  t.add(integer_column("termination", "why the run stopped: 0 converged, 1 infeasible, 2 evaluation_limit, "
                                      "3 seed_undefined, 4 failure, 5 interrupted, 6 searched (a global search)"));
  t.add({"feasible", hdf5::ElementType::int8, "1", "1: the best point meets every target and limit"});
  t.add({"violation", hdf5::ElementType::float64, "1",
         "largest constraint excess at the best point (scaled: misses over their bands, limits over themselves)"});
  t.add({"objective", hdf5::ElementType::float64, "", "the objective quantity at the best point (its own units)"});
  t.add(integer_column("trajectories", "flights the run flew, gradients included"));
  for (std::size_t r = 0; r < rec.runs.size(); ++r) {
    const OptimizationRun& run = rec.runs[r];
    std::size_t k = 0;
    t.values[k++].push_back(double(r));
    for (double v : run.x0) t.values[k++].push_back(v);
    for (double v : run.summary.x) t.values[k++].push_back(v);
    for (double v : run.integer_values) t.values[k++].push_back(v);
    t.values[k++].push_back(double(run.summary.termination));
    t.values[k++].push_back(run.summary.feasible ? 1.0 : 0.0);
    t.values[k++].push_back(run.summary.violation);
    t.values[k++].push_back(run.objective);
    t.values[k++].push_back(double(run.summary.evaluations));
  }
  t.write(f, "runs");
  const hdf5::Group runs = hdf5::Group::open(f, "runs");
  for (std::size_t r = 0; r < rec.runs.size(); ++r) {
    const OptimizationRun& run = rec.runs[r];
    const hdf5::Group g = hdf5::Group::create(runs, "run_" + std::to_string(r));
    g.set_attribute("method", std::string_view(run.method));
    g.set_attribute("seed_origin", std::string_view(run.seed_origin));
    g.set_attribute("termination", std::string_view(to_string(run.summary.termination)));
    g.set_attribute("message", std::string_view(run.summary.message));
    Rows h;
    h.add(integer_column("iteration", "solver call (iterate or line-search trial)"));
    for (std::size_t i = 0; i < n_cont; ++i) {
      h.add({rec.variables[i].key, hdf5::ElementType::float64, rec.variables[i].units, "value at the call"});
    }
    h.add({"objective", hdf5::ElementType::float64, "1", "objective as the solver saw it (relative to the base design)"});
    h.add({"violation", hdf5::ElementType::float64, "1", "largest scaled constraint excess (0: feasible)"});
    h.add({"defined", hdf5::ElementType::int8, "1", "0: the flight failed (no burnout): infeasible"});
    for (std::size_t c = 0; c < run.summary.history.size(); ++c) {
      const NlpIterate& it = run.summary.history[c];
      std::size_t k = 0;
      h.values[k++].push_back(double(c));
      for (double v : it.x) h.values[k++].push_back(v);
      h.values[k++].push_back(it.objective);
      h.values[k++].push_back(it.violation);
      h.values[k++].push_back(it.defined ? 1.0 : 0.0);
    }
    h.write(g, "history");
  }
}

void write_certificate(const hdf5::File& f, const OptimizationRecord& rec) {
  const OptimizationCertificate& c = *rec.certificate;
  const hdf5::Group g = hdf5::Group::create(f, "certificate");
  std::string limits;
  for (RelaxedLimit l : c.relaxed_limits) limits += std::string(limit_key(l)) + "\n";
  g.set_attribute("relaxed_limits", std::string_view(limits));
  std::size_t flown = 0;
  for (const RelaxationRun& r : c.relaxation) flown += r.run.summary.evaluations;
  g.set_attribute("trajectories", static_cast<std::int64_t>(flown));
  {
    const hdf5::Group constraints = hdf5::Group::create(g, "constraints");
    std::vector<std::string> names, states;
    std::vector<double> excess;
    for (const ConstraintState& s : c.constraints) {
      names.push_back(s.name);
      states.push_back(s.state);
      excess.push_back(s.excess);
    }
    hdf5::Dataset::create(constraints, "name", std::span<const std::string>(names),
                          {"", "the constraint (FlightDesignProblem's names)"});
    hdf5::Dataset::create<double>(constraints, "excess", excess,
                                  {"1", "past its allowance: |miss|/band - target_fraction, or value/limit - 1; > 0 violated"});
    hdf5::Dataset::create(constraints, "state", std::span<const std::string>(states),
                          {"", "violated, active (within 1 % of its limit) or slack"});
  }
  const std::size_t n_cont = rec.runs.empty() ? 0 : rec.runs.front().x0.size();
  Rows t;
  t.add(integer_column("limit_index", "the relaxed limit: its line in the relaxed_limits attribute"));
  t.add({"factor", hdf5::ElementType::float64, "1", "the relaxed limit over the study's"});
  t.add({"limit", hdf5::ElementType::float64, "SI", "the relaxed limit (Pa, rad or Pa rad)"});
  t.add({"study_limit", hdf5::ElementType::float64, "SI", "the study's value of that limit (Pa, rad or Pa rad)"});
  t.add(integer_column("start", "the run whose final point seeded this one"));
  t.add(integer_column("termination", "why the run stopped (codes as /runs)"));
  t.add({"feasible", hdf5::ElementType::int8, "1", "1: meets every target, bound and limit, the relaxed one relaxed"});
  t.add({"violation", hdf5::ElementType::float64, "1", "largest scaled constraint excess at the best point"});
  t.add({"objective", hdf5::ElementType::float64, "", "the objective quantity at the best point (its own units)"});
  t.add(integer_column("trajectories", "flights the run flew"));
  t.add({"chosen", hdf5::ElementType::int8, "1", "1: the best run of its limit and factor (the curve's point)"});
  for (std::size_t i = 0; i < n_cont; ++i) {
    t.add({rec.variables[i].key, hdf5::ElementType::float64, rec.variables[i].units, "value at the run's best point"});
  }
  for (const RelaxationRun& r : c.relaxation) {
    std::size_t k = 0;
    const auto index = std::find(c.relaxed_limits.begin(), c.relaxed_limits.end(), r.limit_kind) - c.relaxed_limits.begin();
    t.values[k++].push_back(double(index));
    t.values[k++].push_back(r.factor);
    t.values[k++].push_back(r.limit);
    t.values[k++].push_back(r.study_limit);
    t.values[k++].push_back(double(r.start));
    t.values[k++].push_back(double(r.run.summary.termination));
    t.values[k++].push_back(r.run.summary.feasible ? 1.0 : 0.0);
    t.values[k++].push_back(r.run.summary.violation);
    t.values[k++].push_back(r.run.objective);
    t.values[k++].push_back(double(r.run.summary.evaluations));
    t.values[k++].push_back(r.chosen ? 1.0 : 0.0);
    for (double v : r.run.summary.x) t.values[k++].push_back(v);
  }
  t.write(g, "relaxation");
}

}  // namespace

bool better_run(const OptimizationRun& a, const OptimizationRun& b, ObjectiveSense sense) {
  if (a.summary.values.defined != b.summary.values.defined) return a.summary.values.defined;
  if (a.summary.feasible != b.summary.feasible) return a.summary.feasible;
  if (!a.summary.feasible) return a.summary.violation < b.summary.violation;
  return sense == ObjectiveSense::Maximize ? a.objective > b.objective : a.objective < b.objective;
}

void choose_curve_points(OptimizationCertificate& certificate, ObjectiveSense sense) {
  // The runs of one limit and factor are contiguous (OptimizationCertificate::relaxation's order).
  std::vector<RelaxationRun>& runs = certificate.relaxation;
  for (std::size_t first = 0, end = 0; first < runs.size(); first = end) {
    std::size_t best = first;
    for (end = first; end < runs.size() && runs[end].limit_kind == runs[first].limit_kind &&
                      runs[end].factor == runs[first].factor;
         ++end) {
      if (better_run(runs[end].run, runs[best].run, sense)) best = end;
    }
    for (std::size_t k = first; k < end; ++k) runs[k].chosen = k == best;
  }
}

std::size_t trajectory_count(const OptimizationRecord& record) {
  return std::accumulate(record.runs.begin(), record.runs.end(), record.seed_sweep.size(),
                         [](std::size_t n, const OptimizationRun& r) { return n + r.summary.evaluations; });
}

void write_optimization_file(const std::filesystem::path& path, const Study& study, const OptimizationRecord& rec) {
  {
    hdf5::File f = hdf5::File::create(path);
    write_provenance(f, study);
    f.set_attribute("file_kind", std::string_view("optimization"));
    f.set_attribute("format_version", kOptimizeFormatVersion);
    f.set_attribute("objective", std::string_view(rec.objective));
    f.set_attribute("algorithm", std::string_view(rec.algorithm));
    f.set_attribute("target_fraction", rec.target_fraction);
    f.set_attribute("options_given", std::string_view(rec.options_given));
    f.set_attribute("seed_source", std::string_view(rec.seed_source));
    f.set_attribute("global_algorithm", std::string_view(rec.global_algorithm));
    f.set_attribute("seed", static_cast<std::int64_t>(rec.seed));
    f.set_attribute("threads", static_cast<std::int64_t>(rec.threads));
    f.set_attribute("trajectories", static_cast<std::int64_t>(trajectory_count(rec)));
    f.set_attribute("wall_time_s", rec.wall_time_s);
    f.set_attribute("best_run", rec.best_run ? static_cast<std::int64_t>(*rec.best_run) : std::int64_t{-1});
    f.set_attribute("best_feasible", std::int64_t{rec.best_run && rec.best_feasible});
    if (rec.mpi_ranks > 0) {
      f.set_attribute("mpi_ranks", static_cast<std::int64_t>(rec.mpi_ranks));
      f.set_attribute("mpi_hosts", std::string_view(rec.mpi_hosts));
    }
    write_evaluations(f, rec);
    write_runs(f, rec);
    if (rec.best_run) {
      write_flight_group(f, "best", rec.best_history, rec.best_result);
      const hdf5::Group best = hdf5::Group::open(f, "best");
      best.set_attribute("run", static_cast<std::int64_t>(*rec.best_run));
      const OptimizationRun& run = rec.runs[*rec.best_run];
      std::vector<double> vars = run.summary.x;
      vars.insert(vars.end(), run.integer_values.begin(), run.integer_values.end());
      for (std::size_t i = 0; i < vars.size(); ++i) best.set_attribute(rec.variables[i].key, vars[i]);
    }
    if (rec.certificate) write_certificate(f, rec);
    f.close();
  }
}

}  // namespace theo
