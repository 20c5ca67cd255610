#include "io/results/montecarlo_summary.hpp"

#include "engine/core/config_error.hpp"
#include "engine/core/units.hpp"
#include "io/results/sweep_file.hpp"

namespace theo {

const std::vector<MonteCarloOutput>& monte_carlo_outputs() {
  static const std::vector<MonteCarloOutput> outputs = {
      {"altitude_m", "burnout altitude", "altitude", 1.0, "m"},
      {"inertial_speed_m_s", "burnout inertial speed", "speed", 1.0, "m/s"},
      {"inertial_fpa_rad", "burnout inertial FPA", "FPA", units::kDegPerRad, "deg"},
      {"perigee_altitude_m", "perigee altitude", "perigee", 1.0, "m"},
      {"max_dynamic_pressure_pa", "max q", "max q", 1.0, "Pa"},
      {"max_alpha_rad", "max |alpha|", "max |alpha|", units::kDegPerRad, "deg"},
      {"max_q_alpha_pa_rad", "max q|alpha|", "max q|alpha|", units::kDegPerRad, "Pa deg"},
      {"max_axial_acceleration_g", "max axial load", "max axial", 1.0, "g0"},
      {"mass_kg", "burnout mass", "mass", 1.0, "kg"},
      {"propellant_remaining_kg", "propellant remaining", "propellant", 1.0, "kg"},
  };
  return outputs;
}

MonteCarloSummary summarize_montecarlo(const hdf5::File& file, const std::string& context) {
  require_sweep_file(file, context);
  if (recorded_case_source(file) != CaseSource::Samples) {
    throw ConfigError(context + ": a sweep file, not a Monte Carlo run's (theo montecarlo writes one)");
  }
  if (file.attribute<std::int64_t>("completed") != 1) {
    throw ConfigError(context + ": the Monte Carlo run is not complete: finish it with --resume first");
  }
  MonteCarloSummary s;
  s.samples = std::uint64_t(file.attribute<std::int64_t>("samples"));
  s.seed = std::uint64_t(file.attribute<std::int64_t>("seed"));
  const std::vector<std::string> names = sweep_column_names(file);
  for (const std::string& n : names) {
    if (n == "status") break;  // the dimensions come first, then the burnout record
    s.inputs.push_back(n);
  }
  // One column at a time (and each input's ranks as float), so that the summary of N samples holds
  // about (16 + 4 x inputs) bytes per sample, not the whole table.
  const std::uint64_t n = sweep_row_count(file);
  const auto column = [&](const std::string& name) {
    return std::move(read_sweep_rows(file, {name}, 0, n).columns.front());
  };
  std::vector<std::vector<float>> input_ranks;
  for (const std::string& in : s.inputs) {
    const std::vector<double> r = fractional_ranks(column(in));  // draws are finite
    input_ranks.emplace_back(r.begin(), r.end());
  }
  for (const MonteCarloOutput& o : monte_carlo_outputs()) {
    std::vector<double> v = column(o.column);
    for (double& x : v) x *= o.display_per_si;
    s.outputs.push_back(output_statistics(v));
    std::vector<double> rho;
    if (s.outputs.back().non_finite == 0) {
      const std::vector<double> ranks = fractional_ranks(v);
      for (const std::vector<float>& r : input_ranks) rho.push_back(rank_correlation(r, ranks));
    } else {  // over the samples where the output has a value: the inputs ranked among those
      for (const std::string& in : s.inputs) rho.push_back(spearman_correlation(column(in), v));
    }
    s.correlations.push_back(std::move(rho));
  }
  // The flags in blocks.
  constexpr std::size_t kLimits = 4;
  std::uint64_t exceeded[kLimits] = {0, 0, 0, 0}, classes[3] = {0, 0, 0}, clean = 0;
  const std::vector<std::string> flags{"dynamic_pressure_ok", "alpha_ok", "q_alpha_ok", "axial_acceleration_ok",
                                       "target_class"};
  constexpr std::uint64_t kBlock = 1 << 16;
  for (std::uint64_t first = 0; first < n; first += kBlock) {
    const SweepRows rows = read_sweep_rows(file, flags, first, std::min(kBlock, n - first));
    for (std::size_t i = 0; i < rows.rows(); ++i) {
      bool within = true;
      for (std::size_t k = 0; k < kLimits; ++k) {
        const bool ok = rows.columns[k][i] == 1.0;
        exceeded[k] += !ok;
        within = within && ok;
      }
      const double c = rows.columns[kLimits][i];
      ++classes[c == 2.0 ? 0 : c == 1.0 ? 1 : 2];
      clean += within && c == 2.0;
    }
  }
  const char* limit_names[kLimits] = {"max q above its limit", "max |alpha| above its limit",
                                      "max q|alpha| above its limit", "max axial load above its limit (if set)"};
  for (std::size_t k = 0; k < kLimits; ++k) s.exceedances.emplace_back(limit_names[k], proportion_estimate(exceeded[k], n));
  s.classes.emplace_back("success", proportion_estimate(classes[0], n));
  s.classes.emplace_back("partial success", proportion_estimate(classes[1], n));
  s.classes.emplace_back("fail", proportion_estimate(classes[2], n));
  s.classes.emplace_back("success within every limit", proportion_estimate(clean, n));
  return s;
}

}  // namespace theo
