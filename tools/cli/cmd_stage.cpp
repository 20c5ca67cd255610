/// `theo stage`: optimal serial staging by the Lagrange multiplier (thesis §6.2.1, Eq. 6.4-6.10).
///   theo stage --dv 10300 --payload 60000 --isp 300,448 --inert-fraction 0.06,0.08 [--g0 9.81]
///              [--json]
/// Stages are listed bottom first (any number); V_e = Isp g0, --dv is the required burnout
/// velocity V_b. Prints λ, each stage's payload ratio π_s, ΔV, masses, and GLOW.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "engine/analysis/optimal_staging.hpp"
#include "engine/core/config_error.hpp"
#include "engine/core/units.hpp"
#include "tools/cli/cli_commands.hpp"
#include "tools/cli/cli_validators.hpp"

namespace theo::cli {
namespace {

using namespace theo::analysis;

struct StageOptions {
  double burnout_velocity_m_s = 0.0;
  double payload_kg = 0.0;
  std::vector<double> isp_s;
  std::vector<double> inert_fraction;
  double g0_m_s2 = units::kStandardGravity_m_s2;
  bool json = false;
};

void print_table(const StageOptions& o, const OptimalStaging& r) {
  std::printf("Optimal staging (Lagrange multiplier, thesis Eq. 6.4-6.10): V_b = %.3f m/s, "
              "payload = %.3f kg, g0 = %.5f m/s^2\n", o.burnout_velocity_m_s, o.payload_kg,
              o.g0_m_s2);
  std::printf("  lambda = %.9e s/m\n", r.lagrange_multiplier_s_m);
  std::printf("  %-6s %10s %10s %14s %12s %18s %16s %14s\n", "stage", "Isp_s", "eps",
              "payload_ratio", "dV_m_s", "initial_mass_kg", "propellant_kg", "inert_kg");
  for (std::size_t i = 0; i < r.stages.size(); ++i) {
    const auto& s = r.stages[i];
    std::printf("  %-6zu %10.3f %10.5f %14.8f %12.3f %18.3f %16.3f %14.3f\n", i + 1, o.isp_s[i],
                o.inert_fraction[i], s.payload_ratio, s.delta_v_m_s, s.initial_mass_kg,
                s.propellant_kg, s.inert_kg);
  }
  std::printf("  overall payload ratio pi_b = %.9f\n  GLOW = %.3f kg\n", r.overall_payload_ratio,
              r.glow_kg);
}

void print_json(const OptimalStaging& r) {
  std::printf("{\"lagrange_multiplier_s_m\": %.17g, \"overall_payload_ratio\": %.17g, "
              "\"glow_kg\": %.17g, \"stages\": [", r.lagrange_multiplier_s_m,
              r.overall_payload_ratio, r.glow_kg);
  for (std::size_t i = 0; i < r.stages.size(); ++i) {
    const auto& s = r.stages[i];
    std::printf("%s\n  {\"payload_ratio\": %.17g, \"delta_v_m_s\": %.17g, \"initial_mass_kg\": "
                "%.17g, \"propellant_kg\": %.17g, \"inert_kg\": %.17g}",
                i ? "," : "", s.payload_ratio, s.delta_v_m_s, s.initial_mass_kg, s.propellant_kg,
                s.inert_kg);
  }
  std::printf("\n]}\n");
}

int run(const StageOptions& o) {
  if (o.isp_s.size() != o.inert_fraction.size()) {
    throw ConfigError("--isp has " + std::to_string(o.isp_s.size()) + " value(s) but " +
                      "--inert-fraction has " + std::to_string(o.inert_fraction.size()) +
                      ": give one of each per stage");
  }
  OptimalStagingInputs inputs{{}, o.burnout_velocity_m_s, o.payload_kg};
  for (std::size_t i = 0; i < o.isp_s.size(); ++i) {
    inputs.stages.push_back({o.isp_s[i] * o.g0_m_s2, o.inert_fraction[i]});
  }
  const OptimalStaging result = optimal_staging(inputs);
  if (o.json) {
    print_json(result);
  } else {
    print_table(o, result);
  }
  std::fflush(stdout);
  return std::cout ? 0 : 1;
}

}  // namespace

void register_stage(CLI::App& app, Action& action) {
  auto o = std::make_shared<StageOptions>();
  CLI::App* cmd = app.add_subcommand(
      "stage", "Optimal serial staging by the Lagrange multiplier (thesis 6.2.1, Eq. 6.4-6.10)");
  cmd->footer("Stages bottom first; one --isp and one --inert-fraction per stage. Errors when V_b\n"
              "is not below sum(-V_e ln eps) (infinitely heavy stages) or so low that a stage\n"
              "would get no propellant.");
  cmd->add_option("--dv", o->burnout_velocity_m_s, "Required burnout velocity V_b [m/s]")
      ->required()->check(positive_value());
  cmd->add_option("--payload", o->payload_kg, "Burnout payload [kg]")
      ->required()->check(positive_value());
  cmd->add_option("--isp", o->isp_s, "Isp per stage [s], comma separated, bottom first")
      ->required()->delimiter(',')->check(positive_value());
  cmd->add_option("--inert-fraction", o->inert_fraction,
                  "Inert fraction eps = m_i / (m_i + m_p) per stage, in (0, 1), comma separated")
      ->required()->delimiter(',')->check(open_unit_fraction());
  cmd->add_option("--g0", o->g0_m_s2, "g0 converting Isp to exhaust velocity [m/s^2]")->capture_default_str()
      ->check(positive_value());
  cmd->add_flag("--json", o->json, "Print JSON (full precision)");
  cmd->callback([o, &action] { action = [o] { return run(*o); }; });
}

}  // namespace theo::cli
