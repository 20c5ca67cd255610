/// `theo fly STUDY.toml [--set key=value ...] [--case N] [--json] [-o flight.h5] [--csv flight.csv] [--overwrite]`
/// `theo fly --from RESULTS.h5 [--case N | --top NAME | --run K] ...` (tools/cli/fly_from.hpp)
/// Reading a results file (--from) and writing the HDF5 history (-o) are file commands
/// (tools/cli/file_commands.hpp): a flight that needs neither never loads HDF5.
/// Outputs follow io/files/atomic_output.hpp: written beside, renamed into place; an existing file is
/// replaced only with --overwrite; an input (the study, --from) is never written.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "engine/core/number_text.hpp"
#include "engine/flight/flight.hpp"
#include "engine/flight/flight_result_columns.hpp"
#include "engine/core/units.hpp"
#include "io/files/atomic_output.hpp"
#include "io/results/history_csv.hpp"
#include "engine/core/config_error.hpp"
#include "io/study/study.hpp"
#include "io/study/sweep_spec.hpp"
#include "tools/cli/cli_commands.hpp"
#include "tools/cli/cli_format.hpp"
#include "tools/cli/cli_warnings.hpp"
#include "tools/cli/file_commands.hpp"

namespace theo::cli {

namespace {

struct FlyArgs {
  std::string study;
  std::vector<std::string> sets;
  bool json = false;
  std::string hdf5, csv;
  FlyFrom from;  ///< a results file's flight to fly again (from.file empty: the study's; --case applies to both)
  bool overwrite = false;
};

/// Which realignment the flight used at its pitch events' ends ([pitch] realignment_rate_deg_s).
std::string realignment_text(const PitchProgram& p) {
  if (p.realignment_rate_rad_s == 0.0) return "ends onto the velocity at once (thesis)";
  return "ends pitching onto the velocity at " + fixed_text(p.realignment_rate_rad_s * units::kDegPerRad, 2) + " deg/s";
}

void print_summary(std::ostream& os, const Study& st, const FlightResult& r) {
  const double deg = units::kDegPerRad;
  const double psf = 1.0 / units::kPascalPerPsf;
  const double btu = 1.0 / units::kWattPerM2PerBtuPerFt2S;
  os << "THEO flight: " << st.name << " (" << st.file.string() << ")\n";
  os << "status " << to_string(r.status) << ", target " << to_string(r.target_class)
     << ", limits " << (r.limits_ok() ? "ok" : "VIOLATED") << "\n\n";
  Table t;
  t.row("quantity", "value", "units", "note");
  t.row("burnout time", fixed_text(r.time_s, 3), "s", "");
  t.row("altitude", fixed_text(r.altitude_m, 1), "m", "target " + fixed_text(r.target_altitude_m, 1) +
        ", miss " + fixed_text(r.altitude_miss_m, 1));
  t.row("inertial speed", fixed_text(r.inertial_speed_m_s, 3), "m/s", "circular " + fixed_text(r.target_speed_m_s, 3) +
        ", miss " + fixed_text(r.speed_miss_m_s, 3));
  t.row("inertial flight-path angle", fixed_text(r.inertial_fpa_rad * deg, 4), "deg", "target 0");
  t.row("relative speed", fixed_text(r.relative_speed_m_s, 3), "m/s", "");
  t.row("relative flight-path angle", fixed_text(r.relative_fpa_rad * deg, 4), "deg", "");
  t.row("velocity azimuth", fixed_text(r.relative_azimuth_rad * deg, 3), "deg", "compass heading");
  t.row("latitude / longitude", fixed_text(r.latitude_rad * deg, 4) + " / " + fixed_text(r.longitude_rad * deg, 4),
        "deg", "geocentric");
  t.row("geodetic latitude / altitude", fixed_text(r.geodetic_latitude_rad * deg, 4) + " / " +
        fixed_text(r.geodetic_altitude_m, 1), "deg / m", "ellipsoid normal (as other tools report)");
  t.row("burnout mass", fixed_text(r.mass_kg, 1), "kg", "");
  t.row("GLOW", fixed_text(r.glow_kg, 1), "kg", "");
  t.row("normalized miss", fixed_text(r.normalized_miss, 4), "-", "RSS of miss / tolerance");
  t.row("perigee / apogee altitude", fixed_text(r.perigee_altitude_m / 1000, 3) + " / " +
        fixed_text(r.apogee_altitude_m / 1000, 3), "km", "above equatorial radius");
  t.row("eccentricity / inclination", fixed_text(r.eccentricity, 6) + " / " + fixed_text(r.inclination_rad * deg, 4),
        "- / deg", "");
  const auto verdict = [](bool ok) { return ok ? std::string(" ok") : std::string(" EXCEEDED"); };
  t.row("max dynamic pressure", fixed_text(r.max_dynamic_pressure_pa * psf, 2), "psf",
        fixed_text(r.max_dynamic_pressure_pa, 1) + " Pa at " + fixed_text(r.max_dynamic_pressure_time_s, 3) + " s" +
        verdict(r.dynamic_pressure_ok));
  t.row("  margin to q limit", fixed_text(r.dynamic_pressure_margin_pa * psf, 2), "psf", "limit - max");
  t.row("max alpha (below ceiling)", fixed_text(r.max_alpha_rad * deg, 3), "deg",
        "at " + fixed_text(r.max_alpha_time_s, 3) + " s" + verdict(r.alpha_ok));
  t.row("  margin to alpha limit", fixed_text(r.alpha_margin_rad * deg, 3), "deg", "limit - max");
  t.row("max q*alpha", fixed_text(r.max_q_alpha_pa_rad * deg * psf, 1), "deg psf",
        "at " + fixed_text(r.max_q_alpha_time_s, 3) + " s" + verdict(r.q_alpha_ok));
  t.row("  margin to q*alpha limit", fixed_text(r.q_alpha_margin_pa_rad * deg * psf, 1), "deg psf", "limit - max");
  t.row("max heating indicator k*q*V", fixed_text(r.max_heating_w_m2 * btu, 3), "BTU/ft^2/s",
        fixed_text(r.max_heating_w_m2, 1) + " W/m^2 at " + fixed_text(r.max_heating_time_s, 2) +
        " s; free-molecular q*V (thesis Eq. 3.5) for shroud jettison, not a wall heat flux");
  const std::optional<double>& axial_limit = st.flight.limits.max_axial_acceleration_g;
  t.row("peak axial load factor", fixed_text(r.max_axial_acceleration_g, 3), "g0",
        "at " + fixed_text(r.max_axial_acceleration_time_s, 3) + " s; thrust, drag, lift along the body axis / 9.80665 m/s^2" +
            (axial_limit ? verdict(r.axial_acceleration_ok) : std::string("; no limit")));
  if (axial_limit) {
    t.row("  margin to axial load limit", fixed_text(r.axial_acceleration_margin_g, 3), "g0", "limit - max");
  }
  t.row("lift-off thrust / weight", fixed_text(r.liftoff_thrust_to_weight, 3), "-", "at ignition, on the pad");
  t.row("stage 1 dry before boosters", r.stage1_dry_before_boosters ? "yes" : "no", "-",
        r.stage1_dry_before_boosters
            ? "stage 1 separates at " + fixed_text(r.stage_separation_s, 1) + " s; stage 2 ignites and carries the "
              "burning boosters until they separate at " + fixed_text(r.booster_separation_s, 1) + " s (thesis 7.3)"
            : "");
  t.row("worst miss / tolerance", fixed_text(r.worst_miss_fraction, 3), "-",
        r.success_at_tolerance_edge ? "success AT THE EDGE of a tolerance band" : "");
  t.row("lift-off", fixed_text(r.liftoff_time_s, 3), "s", "");
  t.row("primary pitch", fixed_text(r.primary_pitch_start_s, 3) + " - " + fixed_text(r.primary_pitch_end_s, 3), "s",
        realignment_text(st.flight.pitch));
  t.row("booster separation", fixed_text(r.booster_separation_s, 3), "s", "");
  t.row("stage separation", fixed_text(r.stage_separation_s, 3), "s", "");
  t.row("shroud jettison", fixed_text(r.shroud_jettison_s, 3), "s", "");
  if (st.flight.guidance.closed_loop()) {
    const GuidanceConfig& g = st.flight.guidance;
    t.row("guidance", std::string(to_string(r.guidance_status)), "-",
          std::string(to_string(g.mode)) + " from " + std::string(to_string(g.start)) + ", cycle " +
              fixed_text(g.cycle_s, 2) + " s, " + std::to_string(r.guidance_cycles) + " cycles");
    t.row("  engaged / cutoff", fixed_text(r.guidance_start_s, 3) + " / " + fixed_text(r.guidance_cutoff_s, 3), "s", "");
  }
  t.row("propellant remaining", fixed_text(r.propellant_remaining_kg, 1), "kg",
        "final stage, at the end of powered flight (the flight performance reserve)");
  t.row("dV orbit (circular)", fixed_text(r.dv_orbit_m_s, 1), "m/s", "thesis Eq. 4.13 budget");
  t.row("dV steering loss", fixed_text(r.dv_steering_m_s, 1), "m/s", "");
  t.row("dV drag loss", fixed_text(r.dv_drag_m_s, 1), "m/s", "");
  t.row("dV gravity loss", fixed_text(r.dv_gravity_m_s, 1), "m/s", "");
  t.row("dV rotation", fixed_text(r.dv_rotation_m_s, 1), "m/s", "");
  t.row("dV required", fixed_text(r.dv_required_m_s, 1), "m/s", "");
  t.row("dV propellant", fixed_text(r.dv_propellant_m_s, 1), "m/s", "");
  t.row("integration", std::to_string(r.steps) + " steps", "-", std::to_string(r.rhs_evaluations) + " rhs evaluations");
  t.print(os);
}

void print_json(std::ostream& os, const Study& st, const FlightResult& r) {
  os << "{\"study\": " << json_string(st.name) << ", \"status_name\": "
     << json_string(std::string(to_string(r.status))) << ", \"target_class_name\": "
     << json_string(std::string(to_string(r.target_class)));
  for (const ResultColumn& c : result_columns()) os << ", \"" << c.name << "\": " << json_number(c.get(r));
  os << "}\n";
}

/// The study to fly, its configuration at the flight asked for: the study file (at --case N of its
/// grid), or the flight a results file names (--from).
Study fly_study(const FlyArgs& a) {
  if (a.from.file.empty()) {
    if (a.study.empty()) throw ConfigError("fly: give a study file, or --from RESULTS.h5");
    if (!a.from.top.empty() || a.from.run >= 0) {
      throw ConfigError("fly: --top and --run name a flight of --from RESULTS.h5");
    }
    Study st = load_study(a.study, a.sets);
    if (a.from.case_index >= 0) st.flight = sweep_case_config(st, static_cast<std::uint64_t>(a.from.case_index));
    return st;
  }
  if (!a.study.empty()) throw ConfigError("fly: give either a study file or --from, not both");
  if (!a.sets.empty()) throw ConfigError("fly --from: --set is not allowed: the flight is flown as the file flew it");
  return file_commands().study_to_fly(a.from);
}

int run_fly(const FlyArgs& a) {
  // Outputs are checked and locked before anything is flown.
  const std::vector<std::filesystem::path> inputs{a.study, a.from.file};
  std::optional<AtomicOutput> hdf5_out, csv_out;
  if (!a.hdf5.empty()) hdf5_out.emplace(a.hdf5, OutputRule{a.overwrite, inputs, "-o"});
  if (!a.csv.empty()) {
    if (!a.hdf5.empty() && std::filesystem::absolute(a.hdf5) == std::filesystem::absolute(a.csv)) {
      throw ConfigError("-o and --csv name the same file '" + a.csv + "'");
    }
    csv_out.emplace(a.csv, OutputRule{a.overwrite, inputs, "--csv"});
  }
  const Study st = fly_study(a);
  print_warnings(st, std::cerr);
  FlightHistory history;
  history.interval_s = st.output.history_interval_s;
  const bool want_history = !a.hdf5.empty() || !a.csv.empty();
  const FlightResult r = fly(st.flight, want_history ? &history : nullptr);
  if (a.json) {
    print_json(std::cout, st, r);
  } else {
    print_summary(std::cout, st, r);
  }
  if (hdf5_out) {
    file_commands().write_flight_file(hdf5_out->temp_path(), st, history, r);
    hdf5_out->commit();
  }
  if (csv_out) {
    write_history_csv(csv_out->temp_path(), history);
    csv_out->commit();
  }
  return 0;
}

}  // namespace

void register_fly(CLI::App& app, Action& action) {
  auto args = std::make_shared<FlyArgs>();
  CLI::App* cmd = app.add_subcommand("fly", "Fly one trajectory and print its burnout summary");
  cmd->add_option("study", args->study, "study file (TOML)");
  cmd->add_option("--from", args->from.file,
                  "fly again a flight of this results file: a sweep's case (--case, --top) or an optimization's "
                  "best design (or --run)");
  cmd->add_option("--case", args->from.case_index, "fly case N of the study's [sweep] grid (row N of a sweep file)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--top", args->from.top, "with --from SWEEP.h5: fly the case /top/NAME holds (best_miss: smallest "
                                           "normalized miss, min_glow: lightest successful within limits)");
  cmd->add_option("--run", args->from.run, "with --from OPTIMUM.h5: fly run K's final design instead of the best")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", args->sets, "override a study value: key.path=value (repeatable)");
  cmd->add_flag("--json", args->json, "print the burnout record as JSON");
  cmd->add_option("-o,--output", args->hdf5, "write the full time history to this HDF5 file");
  cmd->add_option("--csv", args->csv, "write the full time history to this CSV file");
  cmd->add_flag("--overwrite", args->overwrite, "replace existing -o / --csv files");
  cmd->callback([args, &action] { action = [args] { return run_fly(*args); }; });
}

}  // namespace theo::cli
