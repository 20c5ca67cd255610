/// `theo budget`: velocity-budget sizing (thesis §6.2.2, Eq. 6.11-6.14, Figs. 6.5, 7.9, 7.11).
///
/// Two-stage (Table 6.1 / Fig. 6.5):
///   theo budget --dv 10300 --payload 60000 --isp 300,448 --inert-fraction 0.06,0.08 --g0 9.81
///               [--f1 0.4] [--steps 101] [--flat-tolerance 0.05] [--csv curve.csv] [--plot glow.png]
/// 2.5-stage (Fig. 7.9): the same options with --isp / --inert-fraction as CORE,UPPER, plus
///   --boosters N --booster-propellant KG --booster-inert KG --booster-isp S --booster-mass-flow KG_S
///   --core-mass-flow KG_S [--fa F --fb F] [--vehicle-core-propellant KG --vehicle-upper-propellant KG]
/// Output: a table with units on stdout; --csv writes the curve (f1,f2,glow_kg) or surface
/// (f_a,f_b,f_c,glow_kg; glow empty where infeasible); --plot renders it with tools/plot/plot_budget.py.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/number_text.hpp"
#include "engine/analysis/half_stage_budget.hpp"
#include "engine/analysis/velocity_budget.hpp"
#include "engine/core/config_error.hpp"
#include "engine/core/units.hpp"
#include "theo/version.hpp"
#include "io/study/study.hpp"
#include "tools/cli/cli_warnings.hpp"
#include "io/files/atomic_output.hpp"
#include "tools/cli/cli_outputs.hpp"
#include "tools/cli/cli_commands.hpp"
#include "tools/cli/cli_python_plot.hpp"
#include "tools/cli/cli_validators.hpp"

namespace theo::cli {
namespace {

using namespace theo::analysis;

struct BudgetOptions {
  double delta_v_m_s = 0.0;
  double payload_kg = 0.0;
  std::vector<double> isp_s;
  std::vector<double> inert_fraction;
  double g0_m_s2 = units::kStandardGravity_m_s2;
  int steps = 101;
  double flat_tolerance = 0.05;
  std::optional<double> f1;
  std::string csv_path;
  std::string plot_path;
  bool overwrite = false;
  // 2.5-stage
  int boosters = 0;
  double booster_propellant_kg = 0.0;
  double booster_inert_kg = 0.0;
  double booster_isp_s = 0.0;
  double booster_mass_flow_kg_s = 0.0;
  double core_mass_flow_kg_s = 0.0;
  std::optional<double> f_a;
  std::optional<double> f_b;
  std::optional<double> vehicle_core_propellant_kg;
  std::optional<double> vehicle_upper_propellant_kg;
  std::string study;  ///< take payload, Isp, inert fractions (and boosters) from this study's vehicle
};

/// Fills the vehicle inputs from a study: 2-stage (stage1 + stage2) or 2.5-stage (boosters +
/// stage1 + stage2). Isp is each stage's vacuum Isp, epsilon = m_i / (m_i + m_p), payload is the
/// burnout payload (the shroud is jettisoned before burnout), booster mass flow is the motor's
/// average (propellant / burn time), and the study's own propellant split is placed on the surface.
void fill_from_study(BudgetOptions& o) {
  const Study st = load_study(o.study);
  print_warnings(st, std::cerr);
  const theo::Vehicle& v = st.flight.vehicle;
  if (!v.stage1 || !v.stage2) {
    throw ConfigError(o.study + ": theo budget --study needs a vehicle with stage1 and stage2 (2- or 2.5-stage)");
  }
  const auto eps = [](const theo::CoreStage& s) { return s.inert_mass_kg / (s.inert_mass_kg + s.propellant_mass_kg); };
  o.payload_kg = v.payload_mass_kg;
  o.isp_s = {v.stage1->engines.engine.vacuum_isp_s, v.stage2->engines.engine.vacuum_isp_s};
  o.inert_fraction = {eps(*v.stage1), eps(*v.stage2)};
  if (v.boosters) {
    o.boosters = v.boosters->count;
    o.booster_propellant_kg = v.boosters->propellant_mass_per_motor_kg();
    o.booster_inert_kg = v.boosters->motor.inert_mass_kg;
    o.booster_isp_s = v.boosters->motor.vacuum_isp_s;
    o.booster_mass_flow_kg_s = o.booster_propellant_kg / v.boosters->burn_time_s();
    o.core_mass_flow_kg_s = v.stage1->engines.mass_flow_kg_s();
    o.vehicle_core_propellant_kg = v.stage1->propellant_mass_kg;
    o.vehicle_upper_propellant_kg = v.stage2->propellant_mass_kg;
  }
}

void require_pair(const std::vector<double>& values, const std::string& option,
                  const std::string& meaning) {
  if (values.size() != 2) {
    throw ConfigError(option + ": " + std::to_string(values.size()) +
                      " value(s) given, expected 2 (" + meaning + ")");
  }
}

/// Writes the CSV when asked, renders the plot when asked (from the CSV, or a scratch copy of it
/// beside the plot), both by the rule of io/files/atomic_output.hpp.
void emit_outputs(const BudgetOptions& o, const std::string& csv,
                  const std::vector<std::string>& marks) {
  CommandOutputs outputs(o.overwrite, {o.study});
  AtomicOutput* csv_out = outputs.claim(o.csv_path, "--csv");
  AtomicOutput* plot_out = outputs.claim(o.plot_path, "--plot");
  if (!csv_out && !plot_out) return;
  const ScratchFile scratch(csv_out ? std::filesystem::path() : std::filesystem::path(plot_out->temp_path().string() + ".csv"));
  const std::filesystem::path path = csv_out ? csv_out->temp_path() : scratch.path();
  write_text_file(path, csv, csv_out ? "--csv '" + o.csv_path + "'" : "--plot '" + o.plot_path + "'");
  if (plot_out) {
    std::vector<std::string> arguments{path.string(), plot_out->temp_path().string()};
    arguments.insert(arguments.end(), marks.begin(), marks.end());
    run_plot_script("plot_budget.py", arguments);
  }
  outputs.commit_all();
}

std::string csv_header(const BudgetOptions& o, const std::string& kind) {
  return "# " + kind + " written by theo " + std::string(kEngineVersion) +
         "\n# total_delta_v_m_s=" + number_text(o.delta_v_m_s) + " payload_kg=" + number_text(o.payload_kg) +
         " g0_m_s2=" + number_text(o.g0_m_s2) + "\n";
}

void print_stage_row(const char* name, double fraction, const StageMasses& s) {
  std::printf("  %-8s %8.5f %12.3f %16.3f %14.3f %18.3f\n", name, fraction, s.delta_v_m_s,
              s.propellant_kg, s.inert_kg, s.ignition_mass_kg);
}

void print_two_stage_point(const TwoStageBudget& budget, double f1) {
  const auto sized = size_two_stage(budget, f1);
  if (!sized) {
    std::printf("\nAt f1 = %.6g: infeasible (a stage has eps * exp(dV / (Isp g0)) >= 1)\n", f1);
    return;
  }
  std::printf("\nAt f1 = %.6g:\n  %-8s %8s %12s %16s %14s %18s\n", f1, "stage", "f", "dV_m_s",
              "propellant_kg", "inert_kg", "ignition_mass_kg");
  print_stage_row("1", f1, (*sized)[0]);
  print_stage_row("2", 1.0 - f1, (*sized)[1]);
  std::printf("  GLOW = %.3f kg\n", (*sized)[0].ignition_mass_kg);
}

int run_two_stage(const BudgetOptions& o) {
  require_pair(o.isp_s, "--isp", "stage 1, stage 2 Isp [s]");
  require_pair(o.inert_fraction, "--inert-fraction", "stage 1, stage 2");
  const TwoStageBudget budget{o.delta_v_m_s,
                              o.payload_kg,
                              {BudgetStage{o.isp_s[0], o.inert_fraction[0]},
                               BudgetStage{o.isp_s[1], o.inert_fraction[1]}},
                              o.g0_m_s2};
  validate(budget);
  const Minimum minimum = two_stage_minimum(budget);
  const FlatBand band = two_stage_flat_band(budget, minimum, o.flat_tolerance);
  const auto curve = two_stage_curve(budget, o.steps);
  const CurvePoint* grid_best = nullptr;
  std::string csv = csv_header(o, "Two-stage GLOW(f1) velocity-budget curve") + "f1,f2,glow_kg\n";
  for (const auto& point : curve) {
    csv += number_text(point.f1) + "," + number_text(1.0 - point.f1) + "," +
           (point.glow_kg ? number_text(*point.glow_kg) : "") + "\n";
    if (point.glow_kg && (!grid_best || *point.glow_kg < *grid_best->glow_kg)) grid_best = &point;
  }

  std::printf("Two-stage velocity budget (thesis Eq. 6.11): dV_total = %.3f m/s, payload = %.3f kg, "
              "g0 = %.5f m/s^2\n", o.delta_v_m_s, o.payload_kg, o.g0_m_s2);
  std::printf("  stage 1: Isp = %.3f s, eps = %.4f;  stage 2: Isp = %.3f s, eps = %.4f\n",
              o.isp_s[0], o.inert_fraction[0], o.isp_s[1], o.inert_fraction[1]);
  const FractionRange range = two_stage_feasible_f1(budget);
  std::printf("  feasible f1 range: [%.6f, %.6f]\n", range.lo, range.hi);
  print_two_stage_point(budget, minimum.argument);
  std::printf("Minimum GLOW (golden section): %.3f kg at f1 = %.6f, f2 = %.6f\n", minimum.value,
              minimum.argument, 1.0 - minimum.argument);
  if (grid_best) {
    std::printf("Grid minimum (%d steps): %.3f kg at f1 = %.6f\n", o.steps, *grid_best->glow_kg,
                grid_best->f1);
  }
  std::printf("Flat band (GLOW <= %.4g x minimum): f1 in [%.6f, %.6f], width %.6f\n",
              1.0 + band.tolerance, band.lo, band.hi, band.width());
  std::vector<std::string> marks{"--minimum", number_text(minimum.argument) + "," + number_text(minimum.value)};
  if (o.f1) {
    print_two_stage_point(budget, *o.f1);
    if (const auto glow = two_stage_glow_kg(budget, *o.f1)) {
      marks.insert(marks.end(), {"--point", number_text(*o.f1) + "," + number_text(*glow)});
    }
  }
  emit_outputs(o, csv, marks);
  return std::cout ? 0 : 1;
}

void print_half_stage_point(const HalfStageBudget& budget, double f_a, double f_b) {
  const auto s = size_half_stage(budget, f_a, f_b);
  if (!s) {
    std::printf("\nAt f_A = %.6g, f_B = %.6g: infeasible\n", f_a, f_b);
    return;
  }
  std::printf("\nAt f_A = %.6f, f_B = %.6f, f_C = %.6f:\n", f_a, f_b, 1.0 - f_a - f_b);
  std::printf("  phase dV [m/s]: A %.3f  B %.3f  C %.3f\n", s->delta_v_a_m_s, s->delta_v_b_m_s,
              s->delta_v_c_m_s);
  std::printf("  boosters: propellant %.3f kg, inert %.3f kg (all boosters)\n",
              s->booster_propellant_kg, s->booster_inert_kg);
  std::printf("  core: propellant %.3f kg (phase A %.3f kg, Eq. 6.14; phase B %.3f kg), inert %.3f kg\n",
              s->core_propellant_phase_a_kg + s->core_propellant_phase_b_kg,
              s->core_propellant_phase_a_kg, s->core_propellant_phase_b_kg, s->core_inert_kg);
  std::printf("  upper: propellant %.3f kg, inert %.3f kg\n", s->upper_propellant_kg,
              s->upper_inert_kg);
  std::printf("  phase-A inert ratio (booster + core inert) / phase-A propellant: %.6f\n",
              s->phase_a_inert_ratio);
  std::printf("  GLOW = %.3f kg\n", s->glow_kg);
}

int run_half_stage(const BudgetOptions& o) {
  require_pair(o.isp_s, "--isp", "core, upper-stage Isp [s] for a 2.5-stage budget");
  require_pair(o.inert_fraction, "--inert-fraction", "core, upper stage for a 2.5-stage budget");
  const HalfStageBudget budget{
      o.delta_v_m_s,
      o.payload_kg,
      analysis::BoosterSet{o.boosters, o.booster_propellant_kg, o.booster_inert_kg, o.booster_isp_s,
                 o.booster_mass_flow_kg_s},
      analysis::CoreStage{o.isp_s[0], o.inert_fraction[0], o.core_mass_flow_kg_s},
      BudgetStage{o.isp_s[1], o.inert_fraction[1]},
      o.g0_m_s2};
  validate(budget);
  const SurfaceMinimum minimum = half_stage_minimum(budget, o.steps);
  std::string csv =
      csv_header(o, "2.5-stage GLOW(f_A, f_B) velocity-budget surface") + "f_a,f_b,f_c,glow_kg\n";
  for (const auto& p : half_stage_surface(budget, o.steps)) {
    csv += number_text(p.f_a) + "," + number_text(p.f_b) + "," + number_text(std::max(0.0, 1.0 - p.f_a - p.f_b)) +
           "," + (p.glow_kg ? number_text(*p.glow_kg) : "") + "\n";
  }
  const double v_e_a = phase_a_exhaust_velocity_m_s(budget);
  std::printf("2.5-stage velocity budget (thesis Eq. 6.11, 6.13, 6.14): dV_total = %.3f m/s, "
              "payload = %.3f kg, g0 = %.5f m/s^2\n", o.delta_v_m_s, o.payload_kg, o.g0_m_s2);
  std::printf("  phase A exhaust velocity (Eq. 6.13): %.3f m/s (Isp_avg %.3f s)\n", v_e_a,
              v_e_a / o.g0_m_s2);
  print_half_stage_point(budget, minimum.f_a, minimum.f_b);
  std::printf("Minimum GLOW (grid %d steps, refined): %.3f kg at f_A = %.6f, f_B = %.6f, f_C = %.6f\n",
              o.steps, minimum.glow_kg, minimum.f_a, minimum.f_b, 1.0 - minimum.f_a - minimum.f_b);
  std::vector<std::string> marks{"--minimum", number_text(minimum.f_a) + "," + number_text(minimum.f_b) +
                                                  "," + number_text(minimum.glow_kg)};
  if (o.f_a || o.f_b) {
    if (!o.f_a || !o.f_b) throw ConfigError("--fa and --fb must be given together");
    if (*o.f_a + *o.f_b > 1.0) {
      throw ConfigError("--fa " + number_text(*o.f_a) + " + --fb " + number_text(*o.f_b) +
                        " exceeds 1 (f_C = 1 - f_A - f_B must be >= 0)");
    }
    print_half_stage_point(budget, *o.f_a, *o.f_b);
  }
  if (o.vehicle_core_propellant_kg || o.vehicle_upper_propellant_kg) {
    if (!o.vehicle_core_propellant_kg || !o.vehicle_upper_propellant_kg) {
      throw ConfigError(
          "--vehicle-core-propellant and --vehicle-upper-propellant must be given together");
    }
    const VehiclePosition v = locate_half_stage_vehicle(
        budget, {*o.vehicle_core_propellant_kg, *o.vehicle_upper_propellant_kg});
    std::printf("\nVehicle: f_A = %.6f, f_B = %.6f, f_C = %.6f, ideal dV = %.3f m/s, GLOW = %.3f kg\n",
                v.f_a, v.f_b, 1.0 - v.f_a - v.f_b, v.delta_v_m_s, v.glow_kg);
    if (v.surface_glow_kg) {
      std::printf("  budget surface at the vehicle's (f_A, f_B): GLOW = %.3f kg\n", *v.surface_glow_kg);
      marks.insert(marks.end(), {"--point", number_text(v.f_a) + "," + number_text(v.f_b) + "," +
                                                number_text(*v.surface_glow_kg)});
    } else {
      std::printf("  budget surface at the vehicle's (f_A, f_B): infeasible\n");
    }
  }
  emit_outputs(o, csv, marks);
  return std::cout ? 0 : 1;
}

}  // namespace

void register_budget(CLI::App& app, Action& action) {
  auto o = std::make_shared<BudgetOptions>();
  CLI::App* cmd = app.add_subcommand(
      "budget",
      "Velocity-budget sizing (thesis 6.2.2): GLOW vs. stage dV fraction, two-stage curve or, with "
      "--boosters, 2.5-stage surface");
  cmd->footer(
      "Two-stage: --isp and --inert-fraction are STAGE1,STAGE2; f1 is stage 1's share of --dv.\n"
      "2.5-stage (--boosters N > 0): --isp and --inert-fraction are CORE,UPPER; phase A = boosters\n"
      "+ core together (exhaust velocity mass-flow averaged, Eq. 6.13), B = core alone, C = upper\n"
      "stage, f_C = 1 - f_A - f_B. Booster propellant is fixed; the core supplies the rest of\n"
      "phase A (Eq. 6.14). Inert masses: eps m_p / (1 - eps) (Eq. 7.1).\n"
      "Infeasible points (eps exp(dV / (Isp g0)) >= 1) are reported, and left empty in the CSV.\n"
      "--plot runs /usr/bin/python3 tools/plot/plot_budget.py ($THEO_SOURCE_DIR/tools/plot, the\n"
      "source tree of a build-tree theo, or PREFIX/share/theo/plot of an installed one).");
  const CLI::Validator positive = positive_value();
  const CLI::Validator fraction = unit_fraction();
  cmd->add_option("--dv", o->delta_v_m_s, "Total propellant dV the budget must supply [m/s]")
      ->required()->check(positive);
  CLI::Option* payload = cmd->add_option("--payload", o->payload_kg, "Burnout payload above the top stage [kg]")
      ->check(positive);
  CLI::Option* isp = cmd->add_option("--isp", o->isp_s, "Isp [s], comma separated: STAGE1,STAGE2 or CORE,UPPER")
      ->delimiter(',')->check(positive);
  CLI::Option* inert = cmd->add_option("--inert-fraction", o->inert_fraction,
                  "Inert fractions eps = m_i / (m_i + m_p) in [0, 1), comma separated")
      ->delimiter(',')->check(inert_fraction_value());
  CLI::Option* study = cmd->add_option("--study", o->study,
                  "Take payload, Isp, inert fractions and boosters from this study's vehicle (instead of "
                  "--payload/--isp/--inert-fraction/--booster-*); its propellant split is placed on the surface")
      ->check(CLI::ExistingFile)->excludes(payload)->excludes(isp)->excludes(inert);
  cmd->add_option("--g0", o->g0_m_s2, "g0 converting Isp to exhaust velocity [m/s^2] (the thesis's "
                  "budget numbers use 9.81)")->capture_default_str()->check(positive);
  cmd->add_option("--steps", o->steps, "Grid points per fraction axis from 0 to 1")->capture_default_str()
      ->check(CLI::Range(2, 100001));
  cmd->add_option("--flat-tolerance", o->flat_tolerance,
                  "Flat band: f1 range where GLOW <= (1 + tol) x minimum (two-stage)")->capture_default_str()
      ->check(positive);
  cmd->add_option("--f1", o->f1, "Two-stage: also size the vehicle at this stage-1 fraction")
      ->check(fraction);
  cmd->add_option("--csv", o->csv_path, "Write the curve / surface as CSV to this file");
  cmd->add_option("--plot", o->plot_path, "Render the curve / surface as PNG to this file");
  cmd->add_flag("--overwrite", o->overwrite, "replace existing --csv / --plot files");
  CLI::Option* boosters =
      cmd->add_option("--boosters", o->boosters, "2.5-stage: number of strap-on boosters")
          ->check(CLI::Range(1, 1000));
  const auto booster_option = [&](const char* name, double& value, const char* help) {
    CLI::Option* option = cmd->add_option(name, value, help)->needs(boosters);
    boosters->needs(option);  // a 2.5-stage budget needs every booster and core-flow input
    return option;
  };
  booster_option("--booster-propellant", o->booster_propellant_kg, "Propellant per booster [kg]")
      ->check(positive);
  booster_option("--booster-inert", o->booster_inert_kg, "Inert mass per booster [kg]")
      ->check(non_negative_value());
  booster_option("--booster-isp", o->booster_isp_s, "Booster Isp [s]")->check(positive);
  booster_option("--booster-mass-flow", o->booster_mass_flow_kg_s,
                 "Propellant mass flow per booster [kg/s]")->check(positive);
  booster_option("--core-mass-flow", o->core_mass_flow_kg_s,
                 "Core propellant mass flow, all core engines [kg/s]")->check(positive);
  cmd->add_option("--fa", o->f_a, "2.5-stage: also size the vehicle at this phase-A fraction")
      ->needs(boosters)->check(fraction);
  cmd->add_option("--fb", o->f_b, "2.5-stage: ... and this phase-B fraction")
      ->needs(boosters)->check(fraction);
  cmd->add_option("--vehicle-core-propellant", o->vehicle_core_propellant_kg,
                  "2.5-stage: locate a vehicle with this core propellant [kg] on the surface")
      ->needs(boosters)->check(positive);
  cmd->add_option("--vehicle-upper-propellant", o->vehicle_upper_propellant_kg,
                  "2.5-stage: ... and this upper-stage propellant [kg]")
      ->needs(boosters)->check(positive);
  CLI::Option* f1 = cmd->get_option("--f1");
  f1->excludes(boosters);
  study->excludes(boosters);
  cmd->callback([o, &action] {
    action = [o] {
      if (!o->study.empty()) {
        fill_from_study(*o);
      } else if (o->payload_kg <= 0 || o->isp_s.empty() || o->inert_fraction.empty()) {
        throw ConfigError("theo budget: give --payload, --isp and --inert-fraction, or --study STUDY.toml");
      }
      return o->boosters > 0 ? run_half_stage(*o) : run_two_stage(*o);
    };
  });
}

}  // namespace theo::cli
