#include "tools/cli/export_optimization.hpp"

#include <iostream>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"
#include "engine/flight/flight_result_columns.hpp"
#include "io/results/optimize_designs.hpp"
#include "io/results/results_file.hpp"
#include "tools/cli/cli_format.hpp"

namespace theo::cli {

namespace {

/// One row per run: run, seed_origin, then the other /runs columns in file order.
std::string runs_csv(const hdf5::File& f) {
  const hdf5::Group runs = hdf5::Group::open(f, "runs");
  std::vector<std::string> names{"run"};
  for (const std::string& n : runs.dataset_names()) {
    if (n != "run") names.push_back(n);
  }
  std::vector<std::vector<double>> columns;
  for (const std::string& n : names) columns.push_back(hdf5::Dataset::open(runs, n).read<double>());
  std::vector<std::string> header = names;
  header.insert(header.begin() + 1, "seed_origin");
  std::string text = csv_line(header);
  for (std::size_t r = 0; r < columns.front().size(); ++r) {
    std::vector<std::string> fields;
    for (const auto& c : columns) fields.push_back(number_text(c[r]));
    const hdf5::Group run = hdf5::Group::open(runs, "run_" + std::to_string(r));
    fields.insert(fields.begin() + 1, run.attribute<std::string>("seed_origin"));
    text += csv_line(fields);
  }
  return text;
}

/// One row: the best run, each variable (continuous, then integer), the burnout record.
std::string best_csv(const hdf5::File& f) {
  const std::uint64_t run = recorded_best_run(f);
  const OptimizeSpec spec = read_optimize_spec(recorded_study(f));
  const RecordedDesign design = best_design(f, spec);
  std::vector<std::string> header{"run"}, fields{std::to_string(run)};
  const auto add = [&](const DesignSpace& space, const std::vector<double>& values) {
    for (std::size_t k = 0; k < space.size(); ++k) {
      header.push_back(space.dimensions()[k].parameter.key());
      fields.push_back(number_text(values[k]));
    }
  };
  add(spec.design.variables, design.continuous);
  add(spec.integers, design.integers);
  const hdf5::Group result = hdf5::Group::open(f, "best/result");
  for (const ResultColumn& c : result_columns()) {
    header.emplace_back(c.name);
    fields.push_back(number_text(hdf5::Dataset::open(result, c.name).read<double>(0, 1).front()));
  }
  return csv_line(header) + csv_line(fields);
}

}  // namespace

int export_optimization(const ExportArgs& a, const hdf5::File& f, AtomicOutput& csv) {
  if (a.successful || a.within_limits || a.top > 0) {
    throw ConfigError(a.file + ": an optimization file: --successful, --within-limits and --top select a sweep's "
                      "cases (export its runs, or its best design with --best)");
  }
  write_text_file(csv.temp_path(), a.best ? best_csv(f) : runs_csv(f), "--csv " + a.csv);
  csv.commit();
  std::cout << "wrote " << (a.best ? "the best design" : std::to_string(recorded_run_count(f)) + " runs") << " to "
            << a.csv << "\n";
  return 0;
}

}  // namespace theo::cli
