#include "io/study/study_schema.hpp"

#include <stdexcept>

#include "engine/core/number_text.hpp"
#include "engine/core/units.hpp"
#include "engine/design/design_parameters.hpp"
#include "engine/flight/flight_config.hpp"
#include "engine/flight/flight_history.hpp"
#include "engine/flight/flight_result_columns.hpp"
#include "engine/models/geodetic.hpp"
#include "engine/optimize/flight_design_problem.hpp"
#include "engine/optimize/nlp_solver.hpp"
#include "io/study/optimize_spec.hpp"
#include "io/study/sweep_spec.hpp"

namespace theo {

namespace {

constexpr double kDeg = units::kDegPerRad;

/// A default as the study writes it: SI value times `per_si`, to 12 significant digits.
std::string shown(double si, double per_si = 1.0) { return number_text(rounded_to_digits(si * per_si, 12)); }

std::vector<StudyKey> make_keys() {
  const FlightConfig fc;
  const LiquidCluster cluster;
  const BoosterSet boosters;
  const SuccessTolerances tol;
  const StructuralLimits lim;
  const IntegratorOptions integ;
  const OutputOptions output;
  const ShroudJettison shroud;
  const GuidanceConfig guidance;
  const OptimizeSpec optimize;
  const std::string required = "required";
  std::string algorithms;
  for (const std::string& a : nlp_algorithms()) algorithms += (algorithms.empty() ? "" : ", ") + a;
  std::string global_algorithms;
  for (const std::string& a : global_search_algorithms()) global_algorithms += (global_algorithms.empty() ? "" : ", ") + a;
  return {
      {"study", "name", "string", "", "", required, "the study's name, recorded in every output file"},
      {"study", "description", "string", "", "", "\"\"", "free text"},
      {"study", "base", "file", "", "", "", "a study this one derives from: its tables merge over the base's key by key"},
      {"study", "remove", "array of key paths", "", "", "", "key paths of the merged base deleted first (a table, a sweep axis, a pitch event)"},
      {"catalog", "engines", "file", "", "", required, "the liquid-engine catalog (TOML, studies/catalog/engines.toml)"},
      {"catalog", "boosters", "file", "", "", required, "the solid-motor catalog (TOML)"},
      {"planet", "constants", "one of wgs84, thesis_table_2_2", "", "", "wgs84", "equatorial radius, flattening, GM, J2, rotation rate"},
      {"planet", "equatorial_radius_m", "number", "m", PlanetConstants::kEquatorialRadius.text(), "the set's", "semi-major axis a: overrides the named set's (its flattening kept)"},
      {"planet", "flattening", "number", "1", PlanetConstants::kFlattening.text(), "the set's", "f = 1 - b/a (not with shape = \"sphere\")"},
      {"planet", "gm_m3_s2", "number", "m^3/s^2", PlanetConstants::kGm.text(), "the set's", "gravitational parameter mu"},
      {"planet", "j2", "number", "1", PlanetConstants::kJ2.text(), "the set's", "second zonal harmonic (gravity = \"j2\" only)"},
      {"planet", "rotation_rate_rad_s", "number", "rad/s", PlanetConstants::kRotationRate.text(), "the set's", "sidereal spin rate omega (not with rotating = false)"},
      {"planet", "shape", "one of ellipsoid, sphere", "", "", "ellipsoid", "sphere: of the equatorial radius"},
      {"planet", "gravity", "one of j2, inverse_square, thesis_inverse_square", "", "", "j2", "thesis_inverse_square: Eq. 2.2-2.4"},
      {"planet", "rotating", "boolean", "", "", "true", "false: a non-rotating planet"},
      {"atmosphere", "model", "one of us76, table", "", "", "us76", "US Standard Atmosphere 1976, or a CSV table"},
      {"atmosphere", "table", "file", "", "", "", "CSV with altitude_m, temperature_k, pressure_pa, density_kg_m3 (model = \"table\")"},
      {"atmosphere", "density_factor", "number", "1", AtmosphereModel::kDensityFactor.text(), "1", "the model's density times this (pressure and temperature as the model's); design key, dispersed by Monte Carlo runs"},
      {"wind", "east_m_s", "number", "m/s", WindProfile::kSpeed.text(), "0", "a constant wind at every altitude: the air's Earth-relative velocity toward the east (a wind from the west is > 0)"},
      {"wind", "north_m_s", "number", "m/s", WindProfile::kSpeed.text(), "0", "its component toward the north (local geocentric axes; give either or both, or a table)"},
      {"wind", "table", "file", "", "", "", "CSV with altitude_m, east_m_s, north_m_s (altitude above the ellipsoid): linear between rows, the end rows' wind held beyond them (two rows: a linear shear)"},
      {"wind", "profiles", "array of files", "", "", "", "wind CSVs as table takes, for the design key wind.profile (their index) to choose from: a Monte Carlo run draws one per sample with distribution = \"choice\""},
      {"wind", "profile", "integer", "1", ">= 0", "0", "the index of profiles flown when wind.profile is not varied; design key"},
      {"wind", "scale", "number", "1", WindProfile::kScale.text(), "1", "the wind (constant, table or chosen profile) times this; design key"},
      {"launch_site", "geocentric_latitude_deg", "number", "deg", kLatitudeRange.text(), required, "pad latitude (geocentric, the thesis's convention)"},
      {"launch_site", "longitude_deg", "number", "deg", kLongitudeRange.text(), required, "pad longitude, east positive"},
      {"launch_site", "azimuth_deg", "number", "deg", LaunchSite::kAzimuth.text(), required, "launch azimuth, a compass heading (90: east)"},
      {"launch_site", "altitude_m", "number", "m", LaunchSite::kAltitude.text(), shown(fc.site.altitude_m), "pad altitude above the ellipsoid (along the radius, as every THEO altitude)"},
      {"initial_state", "geodetic_latitude_deg", "number", "deg", kLatitudeRange.text(), required, "a flight that starts in the air, instead of [launch_site] and [pitch]"},
      {"initial_state", "longitude_deg", "number", "deg", kLongitudeRange.text(), required, ""},
      {"initial_state", "geodetic_altitude_m", "number", "m", InitialState::kGeodeticAltitude.text(), required, "along the ellipsoid normal"},
      {"initial_state", "velocity_north_m_s", "number", "m/s", InitialState::kVelocity.text(), required, "Earth-relative velocity, local geodetic north-east-down"},
      {"initial_state", "velocity_east_m_s", "number", "m/s", InitialState::kVelocity.text(), required, ""},
      {"initial_state", "velocity_down_m_s", "number", "m/s", InitialState::kVelocity.text(), required, ""},
      {"target", "altitude_m", "number", "m", TargetOrbit::kAltitude.text(), required, "burnout altitude above the ellipsoid; the target speed is circular there, the flight-path angle 0"},
      {"tolerances", "altitude_fraction", "number", "1", SuccessTolerances::kFraction.text(), shown(tol.altitude_fraction), "success: |h - h_t| <= f h_t (thesis 2.5.1)"},
      {"tolerances", "velocity_fraction", "number", "1", SuccessTolerances::kFraction.text(), shown(tol.velocity_fraction), "success: |v - v_c| <= f v_c"},
      {"tolerances", "flight_path_angle_deg", "number", "deg", SuccessTolerances::kFlightPathAngle.text(), shown(tol.flight_path_angle_rad, kDeg), "success: |gamma| <= this"},
      {"tolerances", "partial_fpa_min_deg", "number", "deg", SuccessTolerances::kPartialFlightPathAngle.text(), shown(tol.partial_fpa_min_rad, kDeg), "partial success: gamma in [min, max]"},
      {"tolerances", "partial_fpa_max_deg", "number", "deg", "> partial_fpa_min_deg", shown(tol.partial_fpa_max_rad, kDeg), ""},
      {"limits", "max_dynamic_pressure_psf", "number", "psf", StructuralLimits::kMaxDynamicPressure.text(), shown(lim.max_dynamic_pressure_pa, 1.0 / units::kPascalPerPsf), "structural limit on q (thesis 3.2.3)"},
      {"limits", "max_angle_of_attack_deg", "number", "deg", StructuralLimits::kMaxAngleOfAttack.text(), shown(lim.max_angle_of_attack_rad, kDeg), "limit on |alpha| below angle_of_attack_ceiling_m"},
      {"limits", "angle_of_attack_ceiling_m", "number", "m", StructuralLimits::kAngleOfAttackCeiling.text(), shown(lim.angle_of_attack_ceiling_m), "the alpha limit applies below this altitude"},
      {"limits", "max_q_alpha_deg_psf", "number", "deg psf", StructuralLimits::kMaxQAlpha.text(), shown(lim.max_q_alpha_pa_rad, kDeg / units::kPascalPerPsf), "limit on q |alpha|"},
      {"limits", "max_axial_acceleration_g", "number", "g0", StructuralLimits::kMaxAxialAcceleration.text(), "no limit", "limit on the peak axial load factor: sensed acceleration along the body axis over g0 = 9.80665 m/s^2"},
      {"aerodynamics", "drag_table", "file", "", "", "", "CSV of cd against mach (give this or drag_coefficient)"},
      {"aerodynamics", "drag_coefficient", "number", "1", ">= 0", "", "a constant drag coefficient"},
      {"aerodynamics", "drag_alpha_table", "file", "", "", "", "CSV of cd on a full (mach, alpha_deg) grid, alpha_deg >= 0 (drag even in alpha), instead of drag_table: drag that grows with alpha, as Missile DATCOM tabulates it"},
      {"aerodynamics", "drag_factor", "number", "1", Aerodynamics::kDragFactor.text(), "1", "every drag coefficient times this; design key, dispersed by Monte Carlo runs"},
      {"aerodynamics", "lift", "one of none, cl_alpha, table", "", "", required, "lift model"},
      {"aerodynamics", "cl_alpha_table", "file", "", "", "", "CSV of cl_alpha_per_deg against mach (lift = \"cl_alpha\")"},
      {"aerodynamics", "lift_table", "file", "", "", "", "CSV of cl on a full (mach, alpha_deg) grid (lift = \"table\")"},
      {"vehicle", "unpowered", "boolean", "", "", "false", "a body without propulsion: mass_kg and reference_area_m2 only, from an [initial_state]"},
      {"vehicle", "payload_mass_kg", "number", "kg", Vehicle::kPayloadMass.text(), required, "design key"},
      {"vehicle", "shroud_mass_kg", "number", "kg", Vehicle::kShroudMass.text(), required, "jettisoned when the heating indicator falls off ([shroud]); design key"},
      {"vehicle", "core_diameter_m", "number", "m", Vehicle::kCoreDiameter.text(), required, "core cross-section, the reference area"},
      {"vehicle", "mass_kg", "number", "kg", "> 0", required, "an unpowered body's mass"},
      {"vehicle", "reference_area_m2", "number", "m^2", "> 0", required, "an unpowered body's reference area"},
      {"vehicle", "boosters", "table", "", "", "", "strap-on solid boosters"},
      {"vehicle", "stage1", "table", "", "", "", "the liquid core stage that fires from ignition"},
      {"vehicle", "stage2", "table", "", "", "", "the liquid stage that ignites when stage 1 (or the boosters) is spent"},
      {"vehicle.boosters", "motor", "catalog name", "", "", required, "a [boosters] entry of the booster catalog"},
      {"vehicle.boosters", "count", "integer", "1", BoosterSet::kCount.text(), required, "design key"},
      {"vehicle.boosters", "thrust_factor", "number", "1", BoosterSet::kThrustFactor.text(), shown(boosters.thrust_factor), "k: thrust and mass flow x k (thesis 7.8); design key"},
      {"vehicle.boosters", "burn_time_scale", "number", "1", BoosterSet::kBurnTimeScale.text(), shown(boosters.burn_time_scale), "s: the curve stretched in time by s; design key"},
      {"vehicle.boosters", "vacuum_isp_s", "number", "s", SolidMotorSpec::kVacuumIsp.text(), "the catalog's", "override of the catalog entry; design key"},
      {"vehicle.boosters", "nozzle_exit_area_m2", "number", "m^2", SolidMotorSpec::kNozzleExitArea.text(), "the catalog's", "per motor"},
      {"vehicle.boosters", "inert_mass_kg", "number", "kg", SolidMotorSpec::kInertMass.text(), "the catalog's", "per motor, dropped at separation"},
      {"vehicle.boosters", "diameter_m", "number", "m", SolidMotorSpec::kDiameter.text(), "the catalog's", "adds to the reference area"},
      {"vehicle.stage1|stage2", "engine", "catalog name", "", "", required, "an [engines] entry of the engine catalog"},
      {"vehicle.stage1|stage2", "engine_count", "integer", "1", LiquidCluster::kEngineCount.text(), required, "design key"},
      {"vehicle.stage1|stage2", "throttle", "number", "1", LiquidCluster::kThrottle.text(), shown(cluster.throttle), "fraction of rated vacuum thrust; design key"},
      {"vehicle.stage1|stage2", "propellant_mass_kg", "number", "kg", CoreStage::kPropellantMass.text(), required, "usable propellant; design key"},
      {"vehicle.stage1|stage2", "inert_mass_kg", "number", "kg", CoreStage::kInertMass.text(), "", "give this or inert_fraction; design key"},
      {"vehicle.stage1|stage2", "inert_fraction", "number", "1", CoreStage::kInertFraction.text(), "", "eps: m_i = eps m_p / (1 - eps) (thesis Eq. 7.1; its Eq. 7.2 is misprinted); design key"},
      {"vehicle.stage1|stage2", "vacuum_thrust_n", "number", "N", LiquidEngineSpec::kVacuumThrust.text(), "the catalog's", "override of the catalog entry, per engine; design key"},
      {"vehicle.stage1|stage2", "vacuum_isp_s", "number", "s", LiquidEngineSpec::kVacuumIsp.text(), "the catalog's", "design key"},
      {"vehicle.stage1|stage2", "nozzle_exit_area_m2", "number", "m^2", LiquidEngineSpec::kNozzleExitArea.text(), "the catalog's", "per engine"},
      {"vehicle.stage1|stage2", "throttle_events", "array of tables", "", "", "", "throttle changes (a bucket through max q), each one form: time windows in time order, disjoint; or Mach and dynamic-pressure windows, each armed when the one before has ended"},
      {"vehicle.stage1|stage2.throttle_events[i]", "start_s", "number", "s", ThrottleEvent::kStart.text(), "", "a time window: mission time the level starts; design key"},
      {"vehicle.stage1|stage2.throttle_events[i]", "duration_s", "number", "s", ThrottleEvent::kDuration.text(), "", "a time window: how long it holds, then back to the stage's throttle; design key"},
      {"vehicle.stage1|stage2.throttle_events[i]", "start_mach", "number", "1", ThrottleEvent::kMach.text(), "", "a Mach window: the level starts when the air-relative Mach number first reaches this (at once if it already has); design key"},
      {"vehicle.stage1|stage2.throttle_events[i]", "end_mach", "number", "1", "> start_mach", "", "a Mach window: back to the stage's throttle when the Mach number reaches this; design key"},
      {"vehicle.stage1|stage2.throttle_events[i]", "above_dynamic_pressure_psf", "number", "psf", ThrottleEvent::kDynamicPressure.text(), "", "a dynamic-pressure window: the level holds while q exceeds this (down as q rises through it, back up as it falls through it); design key"},
      {"vehicle.stage1|stage2.throttle_events[i]", "level", "number", "1", ThrottleEvent::kLevel.text(), required, "fraction of rated vacuum thrust; the burn lasts as long as the propellant; design key"},
      {"pitch", "primary", "table", "", "", required, "the primary pitch event (ends the vertical rise)"},
      {"pitch", "secondary", "array of tables", "", "", "", "secondary pitch events, in time order, disjoint"},
      {"pitch", "realignment_rate_deg_s", "number", "deg/s", PitchProgram::kRealignmentRate.text(), "0", "0: at a pitch event's end the body axis turns onto the velocity at once (thesis); else it pitches there at this rate, alpha tracked"},
      {"pitch.primary", "start_s", "number", "s", PitchEvent::kStart.text(), required, "mission time since ignition; design key"},
      {"pitch.primary", "duration_s", "number", "s", PitchEvent::kDuration.text(), required, "design key"},
      {"pitch.primary", "rate_deg_s", "number", "deg/s", PitchEvent::kRate.text(), required, "negative pitches over; design key"},
      {"pitch.secondary[i]", "start_s", "number", "s", PitchEvent::kStart.text(), required, "at or after the end of the event before (or give start_after_s); design key"},
      {"pitch.secondary[i]", "start_after_s", "number", "s", PitchEvent::kStartAfter.text(), "", "a chained event: it starts this long after the event before it ends, and moves with it; design key"},
      {"pitch.secondary[i]", "duration_s", "number", "s", PitchEvent::kDuration.text(), required, "unless until_burnout; design key"},
      {"pitch.secondary[i]", "rate_deg_s", "number", "deg/s", PitchEvent::kRate.text(), required, "design key"},
      {"pitch.secondary[i]", "until_burnout", "boolean", "", "", "false", "the event ends at final burnout (the last event only)"},
      {"integrator", "method", "one of adaptive, rk4", "", "", "adaptive", "Dormand-Prince 5(4), or fixed-step RK4 (thesis 5.2)"},
      {"integrator", "relative_tolerance", "number", "1", IntegratorOptions::kRelativeTolerance.text(), shown(integ.relative_tolerance), "local error per step relative to |y|"},
      {"integrator", "relative_tolerance_after_boosters", "number", "1", IntegratorOptions::kRelativeTolerance.text(), "", "from booster separation on (a vehicle with boosters)"},
      {"integrator", "position_tolerance_m", "number", "m", IntegratorOptions::kAbsoluteTolerance.text(), shown(integ.position_tolerance_m), "absolute local error floor"},
      {"integrator", "velocity_tolerance_m_s", "number", "m/s", IntegratorOptions::kAbsoluteTolerance.text(), shown(integ.velocity_tolerance_m_s), ""},
      {"integrator", "mass_tolerance_kg", "number", "kg", IntegratorOptions::kAbsoluteTolerance.text(), shown(integ.mass_tolerance_kg), ""},
      {"integrator", "step_s", "number", "s", IntegratorOptions::kFixedStep.text(), shown(integ.fixed_step_s), "the RK4 step"},
      {"integrator", "max_step_s", "number", "s", IntegratorOptions::kStep.text(), shown(integ.max_step_s), "largest adaptive step"},
      {"integrator", "low_order_forced_steps", "boolean", "", "", integ.low_order_forced_steps ? "true" : "false", "try RK4(3) on steps an event cuts short"},
      {"integrator", "max_flight_time_s", "number", "s", FlightConfig::kMaxFlightTime.text(), shown(fc.max_flight_time_s), "the flight ends with status time_limit here"},
      {"shroud", "jettison_heating_btu_ft2_s", "number", "BTU/ft^2/s", ShroudJettison::kJettisonHeating.text(), shown(shroud.jettison_heating_w_m2, 1.0 / units::kWattPerM2PerBtuPerFt2S), "jettison when k q V falls to this after its peak (thesis 3.2.4)"},
      {"shroud", "heating_k_factor", "number", "1", ShroudJettison::kHeatingKFactor.text(), shown(shroud.heating_k_factor), "k of the heating indicator k q V (thesis Eq. 3.5)"},
      {"guidance", "mode", "one of open_loop, upfg", "", "", "open_loop", "open_loop: the pitch program to burnout (the thesis); upfg: Unified Powered Flight Guidance (Space Shuttle) steers from `start` to a cutoff on the target (altitude, circular speed, flight-path angle 0, in the plane flown at engagement); the pitch program's later events are not flown"},
      {"guidance", "start", "one of shroud_jettison, stage_separation, booster_separation, time", "", "", "shroud_jettison", "the event guidance takes the attitude over at (the boosters must be gone by then)"},
      {"guidance", "start_s", "number", "s", GuidanceConfig::kStart.text(), required, "engagement time with start = \"time\" (after the primary pitch event)"},
      {"guidance", "cycle_s", "number", "s", GuidanceConfig::kCycle.text(), shown(guidance.cycle_s), "the law is re-solved from the state every cycle (0.5-2 s, as real ones run)"},
      {"guidance", "terminal_s", "number", "s", GuidanceConfig::kTerminal.text(), shown(guidance.terminal_s), "the steering is held from the first cycle whose time to go is below this to the cutoff"},
      {"guidance", "inclination_deg", "number", "deg", GuidanceConfig::kInclination.text(), "the plane flown", "the target orbit's inclination: the law steers into that plane through the position at engagement (the pass nearer the plane flown); it must be at least the latitude there"},
      {"output", "history_interval_s", "number", "s", ">= 1e-3 and >= max_flight_time_s / 1e7", shown(output.history_interval_s), "sample spacing of recorded histories; events are always sampled"},
      {"sweep", "case_limit", "integer", "", ">= 1", number_text(double(SweepSpec{}.case_limit)), "larger grids need --yes"},
      {"sweep", "axes", "table", "", "", required, "one axis per design key"},
      {"sweep.axes", "<design key>", "number, { min, max, step } or { values = [...] }", "the key's", "the key's", "", "cases enumerated first axis outermost"},
      {"optimize", "objective", "string", "", "\"minimize Q\", \"maximize Q\" (Q a result column or a variable) or \"none\"", to_string(DesignObjective{}), ""},
      {"optimize", "target_fraction", "number", "1", FlightDesignSpec::kTargetFraction.text(), shown(optimize.design.target_fraction), "targets met within this fraction of each [tolerances] band"},
      {"optimize", "algorithm", "one of " + algorithms, "", "", optimize.solver.algorithm, "NLopt method"},
      {"optimize", "max_evaluations", "integer", "", NlpOptions::kMaxEvaluations.text(), number_text(double(optimize.solver.max_evaluations)), "trajectories per seed, gradients included"},
      {"optimize", "seeds", "integer", "", OptimizeSpec::kSeeds.text(), number_text(double(optimize.seeds)), "best cases of the seed sweep (or --seeds file) optimized per integer combination"},
      {"optimize", "global", "one of " + global_algorithms, "", "", optimize.global.algorithm, "a global search (pagmo2) before the local solver: its best points are the seeds"},
      {"optimize", "global_evaluations", "integer", "", GlobalSearchOptions::kMaxEvaluations.text(), number_text(double(optimize.global.max_evaluations)), "trajectories per global search (island)"},
      {"optimize", "islands", "integer", "", GlobalSearchOptions::kIslands.text(), number_text(double(optimize.global.islands)), "independent global searches per integer combination, each polished"},
      {"optimize", "penalty", "number", "1", GlobalSearchOptions::kPenalty.text(), shown(optimize.global.penalty), "merit = objective + penalty x violation (scaled units)"},
      {"optimize", "seed", "integer", "", ">= 0", number_text(double(optimize.global.seed)), "random streams of the global searches (theo optimize --seed overrides)"},
      {"optimize", "variables", "table", "", "", required, "what the optimizer varies"},
      {"optimize", "seed_sweep", "table", "", "", "", "a coarse sweep over continuous variables whose best cases seed the optimizer"},
      {"optimize", "constraints", "table", "", "", "", "bounds on result columns"},
      {"optimize.variables", "<design key>", "{ min, max }, or { values = [...] } for an integer key", "the key's", "the key's", "", "a continuous key is a variable, an integer key enumerated"},
      {"optimize.seed_sweep", "<continuous variable>", "as a sweep axis", "the key's", "inside the variable's [min, max]", "", ""},
      {"optimize.constraints", "<result column>", "{ min, max } (either or both)", "SI", "", "", "e.g. perigee_altitude_m = { min = 150000.0 }"},
  };
}

}  // namespace

const std::vector<StudyKey>& study_keys() {
  static const std::vector<StudyKey> keys = make_keys();
  return keys;
}

StudyChoice study_choice(const std::string& section, const std::string& key) {
  for (const StudyKey& k : study_keys()) {
    if (k.section != section || k.key != key) continue;
    const std::string prefix = "one of ";
    if (!k.kind.starts_with(prefix)) break;
    StudyChoice choice;
    std::string rest = k.kind.substr(prefix.size());
    for (std::size_t at; (at = rest.find(", ")) != std::string::npos; rest = rest.substr(at + 2)) {
      choice.values.push_back(rest.substr(0, at));
    }
    choice.values.push_back(rest);
    if (k.default_text != "required") choice.fallback = k.default_text;
    return choice;
  }
  throw std::logic_error("study_choice: " + section + "." + key + " is not a choice of the schema");
}

const std::vector<Plausibility>& plausibility_rules() {
  static const std::vector<Plausibility> rules{
      {"target.altitude_m", 100e3, 1e9, "a target below 100 km is inside the atmosphere (kilometres written as metres?)"},
      {"vehicle.stage#.propellant_mass_kg", 100.0, 1e8, "a stage with less than 100 kg of propellant (tonnes written as kilograms?)"},
      {"vehicle.stage#.inert_fraction", 0.0, 0.5, "an inert-mass fraction above 0.5 (a percentage written as a fraction?)"},
      {"vehicle.core_diameter_m", 0.3, 30.0, "a core diameter outside 0.3-30 m (millimetres or centimetres?)"},
      {"vehicle.payload_mass_kg", 0.0, 1e7, "a payload above 10,000 t (grams written as kilograms?)"},
      {"vehicle.stage#.vacuum_isp_s", 150.0, 500.0, "a chemical engine's vacuum Isp outside 150-500 s"},
      {"pitch.primary.rate_deg_s", -5.0, 5.0, "a pitch rate above 5 deg/s (rad/s written as deg/s?)"},
      {"pitch.secondary[i].rate_deg_s", -5.0, 5.0, "a pitch rate above 5 deg/s (rad/s written as deg/s?)"},
  };
  return rules;
}

std::string study_reference_markdown() {
  std::string md =
      "# Study file reference\n\n"
      "Every section and key of a THEO study file (TOML), generated from the loader's schema by "
      "`theo reference` (io/study/study_schema.cpp): units as the study writes them, the admissible "
      "values (the owning type's range) and the default (\"required\" when there is none). Unknown keys "
      "are errors that name the keys the section takes. Annotated example: "
      "`studies/validation/validation.toml`.\n";
  std::string section = "-";
  for (const StudyKey& k : study_keys()) {
    if (k.section != section) {
      section = k.section;
      md += "\n## [" + section + "]\n\n| key | kind | units | values | default | meaning |\n|---|---|---|---|---|---|\n";
    }
    md += "| `" + k.key + "` | " + k.kind + " | " + k.units + " | " + k.range + " | " + k.default_text + " | " +
          k.description + " |\n";
  }
  md += "\n## Design keys\n\nWhat `[sweep.axes]`, `[optimize.variables]` and `[optimize.seed_sweep]` take "
        "(engine/design/design_parameters.cpp):\n\n";
  for (const std::string& line : design_parameter_list()) md += "- `" + line + "`\n";
  md += "\n## Result columns\n\nWhat `[optimize.constraints]` and `objective` can name (SI units; the burnout "
        "record, engine/flight/flight_result_columns.hpp):\n\n";
  for (const ResultColumn& c : result_columns()) {
    md += "- `" + std::string(c.name) + "` [" + c.units + "]: " + c.description + "\n";
  }
  md += "\n## Warnings\n\nValues the loader accepts but a study rarely means; each gives a warning, not an error:\n\n";
  for (const Plausibility& p : plausibility_rules()) {
    md += "- `" + p.path + "` outside [" + number_text(p.low) + ", " + number_text(p.high) + "]: " + p.why + "\n";
  }
  return md;
}

}  // namespace theo
