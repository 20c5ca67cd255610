#include "io/study/study.hpp"

#include "io/files/input_path.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <functional>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"
#include "io/study/atmosphere_csv.hpp"
#include "io/study/catalog.hpp"
#include "io/study/csv_table.hpp"
#include "io/study/study_schema.hpp"
#include "io/study/suggestion.hpp"
#include "io/study/toml_section.hpp"

namespace theo {

namespace {

constexpr double kDeg = units::kRadPerDeg;

/// Study keys that state a field in other units than the type holds it (the type's SI path, the
/// study's key path): each type's `violation()` names its field, the loader names the key.
constexpr KeyRename kEdgeKeys[] = {
    {"launch_site.geocentric_latitude_rad", "launch_site.geocentric_latitude_deg"},
    {"launch_site.longitude_rad", "launch_site.longitude_deg"},
    {"launch_site.azimuth_rad", "launch_site.azimuth_deg"},
    {"initial_state.geodetic_latitude_rad", "initial_state.geodetic_latitude_deg"},
    {"initial_state.longitude_rad", "initial_state.longitude_deg"},
    {"tolerances.flight_path_angle_rad", "tolerances.flight_path_angle_deg"},
    {"guidance.inclination_rad", "guidance.inclination_deg"},
    {"tolerances.partial_fpa_min_rad", "tolerances.partial_fpa_min_deg"},
    {"tolerances.partial_fpa_max_rad", "tolerances.partial_fpa_max_deg"},
    {"limits.max_dynamic_pressure_pa", "limits.max_dynamic_pressure_psf"},
    {"limits.max_angle_of_attack_rad", "limits.max_angle_of_attack_deg"},
    {"limits.max_q_alpha_pa_rad", "limits.max_q_alpha_deg_psf"},
    {"integrator.fixed_step_s", "integrator.step_s"},
    {"max_flight_time_s", "integrator.max_flight_time_s"},
    {"shroud.jettison_heating_w_m2", "shroud.jettison_heating_btu_ft2_s"},
    {"pitch.realignment_rate_rad_s", "pitch.realignment_rate_deg_s"},
    {"*.rate_rad_s", "*.rate_deg_s"},
    {"*.above_dynamic_pressure_pa", "*.above_dynamic_pressure_psf"},
};
/// An unpowered body states its mass and reference area (read_unpowered_body).
constexpr KeyRename kUnpoweredKeys[] = {
    {"vehicle.payload_mass_kg", "vehicle.mass_kg"},
    {"vehicle.core_diameter_m", "vehicle.reference_area_m2"},
};

/// `key` of `s`, one of the words the schema gives it (io/study/study_schema.hpp), or its default.
std::string choice(const TomlSection& s, const std::string& section, const std::string& key) {
  const StudyChoice c = study_choice(section, key);
  return s.choice(key, c.values, c.fallback);
}

/// `key` of `s` in edge units (psf, deg, BTU/ft^2/s) times `si_per_unit`, or `default_si` (the
/// struct's default, kept bit for bit) when the study leaves it out.
double edge_number(const TomlSection& s, const std::string& key, double si_per_unit, double default_si) {
  s.ignore(key);
  return s.has(key) ? s.number(key) * si_per_unit : default_si;
}

/// An integer key (a count): a TOML integer; its range is the type's.
int integer_number(const TomlSection& s, const std::string& key) {
  return static_cast<int>(s.integer_at_least(key, std::numeric_limits<int>::min()));
}

/// [planet]: a named set of constants, each of which the study may override (a set's constant
/// is its default), then the shape, gravity and rotation choices, which may not contradict an
/// override (a sphere with a flattening, point-mass gravity with a J2, no rotation with a rate).
Planet read_planet(const TomlSection& s) {
  const std::string constants = choice(s, "planet", "constants");
  const std::string shape = choice(s, "planet", "shape");
  const std::string gravity = choice(s, "planet", "gravity");
  const bool rotating = s.boolean("rotating", true);
  PlanetConstants c = constants == "wgs84" ? wgs84_constants() : thesis_table_2_2_constants();
  const auto contradicts = [&](const char* key, bool no, const std::string& why) {
    if (no && s.has(key)) s.fail(key, "not with " + why);
  };
  contradicts("flattening", shape == "sphere", "shape = \"sphere\" (a sphere has flattening 0)");
  contradicts("j2", gravity != "j2", "gravity = \"" + gravity + "\" (J2 is used by gravity = \"j2\" only)");
  contradicts("rotation_rate_rad_s", !rotating, "rotating = false (give one or the other)");
  const std::optional<double> radius_m = s.optional_number("equatorial_radius_m");
  const std::optional<double> flattening = s.optional_number("flattening");
  if (radius_m || flattening) {  // else the set's radii as it states them (bit for bit)
    const double f = flattening.value_or(c.flattening());
    c.equatorial_radius_m = radius_m.value_or(c.equatorial_radius_m);
    c.polar_radius_m = c.equatorial_radius_m * (1.0 - f);
  }
  c.gm_m3_s2 = s.number("gm_m3_s2", c.gm_m3_s2);
  c.rotation_rate_rad_s = s.number("rotation_rate_rad_s", c.rotation_rate_rad_s);
  c.j2 = s.number("j2", c.j2);
  s.finish();
  s.fail_on(c.violation());
  if (shape == "sphere") c = spherical(c);
  if (gravity == "inverse_square") c = without_j2(c);
  if (!rotating) c = non_rotating(c);
  return Planet(c, gravity == "thesis_inverse_square" ? GravityModelKind::ThesisInverseSquare
                                                      : GravityModelKind::CentralJ2);
}

InitialState read_initial_state(const TomlSection& s) {
  InitialState st;
  st.geodetic_latitude_rad = s.number("geodetic_latitude_deg") * kDeg;
  st.longitude_rad = s.number("longitude_deg") * kDeg;
  st.geodetic_altitude_m = s.number("geodetic_altitude_m");
  st.velocity_north_m_s = s.number("velocity_north_m_s");
  st.velocity_east_m_s = s.number("velocity_east_m_s");
  st.velocity_down_m_s = s.number("velocity_down_m_s");
  s.finish();
  return st;
}

AtmosphereModel read_atmosphere(const std::optional<TomlSection>& s) {
  if (!s) return AtmosphereModel{};
  const std::string model = choice(*s, "atmosphere", "model");
  s->ignore("table");
  AtmosphereModel out;
  if (model == "table") out = AtmosphereModel(read_table_atmosphere(s->existing_file("table")));
  out.set_density_factor(s->number("density_factor", out.density_factor()));
  s->finish();
  return out;
}

/// A wind CSV (altitude_m, east_m_s, north_m_s): its points, linear between them, held beyond its ends.
WindProfile read_wind_table(const std::filesystem::path& file) {
  const CsvTable t = read_csv(file, {"altitude_m", "east_m_s", "north_m_s"});
  WindProfile wind(t.column("altitude_m"), t.column("east_m_s"), t.column("north_m_s"), file.string());
  if (const auto v = wind.violation()) {  // "east_m_s[k]": data row k + 1
    const std::size_t open = v->field.find('[');
    throw ConfigError(file.string() + ": data row " + std::to_string(std::stoul(v->field.substr(open + 1)) + 1) +
                      ": " + v->field.substr(0, open) + " = " + number_text(v->value) + ": must be " + v->constraint);
  }
  return wind;
}

/// [wind] into `fc`: a constant wind (`east_m_s` and/or `north_m_s`, the other 0), the profile of a
/// CSV `table`, or a list of CSV `profiles` (the design key wind.profile chooses one; `profile`
/// flies by default); `scale` multiplies whichever it is.
void read_wind(const TomlSection& s, FlightConfig& fc) {
  const bool constant = s.has("east_m_s") || s.has("north_m_s");
  const int given = int(constant) + int(s.has("table")) + int(s.has("profiles"));
  if (given != 1) {
    s.fail(given == 0 ? "east_m_s" : (s.has("table") ? "table" : "profiles"),
           std::string(given == 0 ? "missing: " : "") +
               "give one of a table (CSV of altitude_m, east_m_s, north_m_s), profiles (a list of such CSVs) or a "
               "constant wind (east_m_s and/or north_m_s)");
  }
  s.ignore("table");
  s.ignore("profiles");
  s.ignore("profile");  // read with profiles only
  if (constant) {
    fc.wind = WindProfile::constant(s.number("east_m_s", 0.0), s.number("north_m_s", 0.0));
  } else if (s.has("table")) {
    fc.wind = read_wind_table(s.existing_file("table"));
  } else {
    const toml::array* list = s.array("profiles");
    if (!list || list->empty()) s.fail("profiles", "expected a non-empty array of CSV file names");
    for (const auto& entry : *list) {
      const auto name = entry.value<std::string>();
      if (!name) s.fail("profiles", "every element must be a file name (a string)");
      const std::filesystem::path file = s.file().parent_path() / *name;
      if (!std::filesystem::is_regular_file(file)) s.fail("profiles", "no such file: " + file.string());
      fc.wind_profiles.push_back(read_wind_table(file));
    }
    const long index = s.integer_at_least("profile", 0, 0);
    if (std::size_t(index) >= fc.wind_profiles.size()) {
      s.fail("profile", "must be an index of profiles (0 .. " + std::to_string(fc.wind_profiles.size() - 1) + ")");
    }
    fc.wind_profile_index = std::size_t(index);
    fc.wind = fc.wind_profiles[fc.wind_profile_index];
  }
  fc.wind.set_scale(s.number("scale", 1.0));
  s.fail_on(fc.wind.violation());
  s.finish();
}

/// A coefficient on a full (Mach, alpha) grid from a CSV in long format: one row per (mach,
/// alpha_deg), sorted by mach then alpha_deg, the coefficient in column `value` (cl, cd).
CoefficientTable2D read_grid_table(const std::filesystem::path& file, const char* value) {
  const CsvTable t = read_csv(file, {"mach", "alpha_deg", value});
  std::vector<double> mach, alpha;
  for (double m : t.column("mach")) {
    if (mach.empty() || m != mach.back()) mach.push_back(m);
  }
  const std::size_t n_alpha = t.rows() / mach.size();
  for (std::size_t j = 0; j < n_alpha; ++j) alpha.push_back(t.column("alpha_deg")[j]);
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (t.column("mach")[i] != mach[i / n_alpha] || t.column("alpha_deg")[i] != alpha[i % n_alpha]) {
      throw ConfigError(file.string() + ": data row " + std::to_string(i + 1) +
                        ": expected a full grid sorted by mach then alpha_deg");
    }
  }
  return CoefficientTable2D(mach, alpha, t.column(value), file.string());
}

/// Drag coefficient vs Mach: a CSV `drag_table`, or one constant `drag_coefficient` (a table of
/// one row, clamped: the same lookup); for a CD(Mach, alpha) `drag_alpha_table`, its zero-alpha
/// column (Aerodynamics::set_drag_alpha_table).
Table1D read_drag(const TomlSection& s) {
  if (int(s.has("drag_table")) + int(s.has("drag_coefficient")) + int(s.has("drag_alpha_table")) != 1) {
    s.fail("drag_table", "give exactly one of drag_table (CSV of cd vs mach), drag_alpha_table (CSV of cd vs mach "
                         "and alpha_deg) or drag_coefficient");
  }
  if (s.has("drag_alpha_table")) {
    const auto file = s.existing_file("drag_alpha_table");
    return read_grid_table(file, "cd").at_first_alpha(file.string());
  }
  if (s.has("drag_coefficient")) {
    return Table1D({0.0}, {s.number_where("drag_coefficient", is_non_negative, ">= 0")},
                   s.key_path("drag_coefficient"));
  }
  const auto drag_file = s.existing_file("drag_table");
  Table1D cd = table_from_csv(drag_file, "mach", "cd");
  for (double v : cd.y()) {
    if (v < 0) throw ConfigError(drag_file.string() + ": cd must be >= 0");
  }
  return cd;
}

Aerodynamics read_aerodynamics(const TomlSection& s) {
  Table1D cd = read_drag(s);
  const std::string lift = choice(s, "aerodynamics", "lift");
  s.ignore("cl_alpha_table");
  s.ignore("lift_table");
  s.ignore("drag_alpha_table");  // read by read_drag and below when given
  Aerodynamics out(cd);
  if (lift == "cl_alpha") {
    out = Aerodynamics(cd, table_from_csv(s.existing_file("cl_alpha_table"), "mach", "cl_alpha_per_deg"));
  } else if (lift == "table") {
    out = Aerodynamics(cd, read_grid_table(s.existing_file("lift_table"), "cl"));
  }
  if (s.has("drag_alpha_table")) {
    const auto file = s.existing_file("drag_alpha_table");
    CoefficientTable2D cd_alpha = read_grid_table(file, "cd");
    for (double v : cd_alpha.values()) {
      if (v < 0) throw ConfigError(file.string() + ": cd must be >= 0");
    }
    out.set_drag_alpha_table(std::move(cd_alpha));
  }
  out.set_drag_factor(s.number("drag_factor", out.drag_factor()));
  s.finish();
  return out;
}

/// "not in the engine catalog FILE (did you mean ...?); it has A, B, ...".
template <class Entry>
std::string not_in_catalog(const std::string& name, const char* kind, const std::map<std::string, Entry>& catalog,
                           const std::filesystem::path& file) {
  std::vector<std::string> names;
  std::string list;
  for (const auto& [n, entry] : catalog) {
    names.push_back(n);
    list += (list.empty() ? "" : ", ") + n;
  }
  return std::string("not in the ") + kind + " catalog " + file.string() + did_you_mean(name, names) + "; it has " + list;
}

LiquidEngineSpec engine_with_overrides(const TomlSection& s, const Catalog& cat) {
  const std::string name = s.string("engine");
  const auto it = cat.engines.find(name);
  if (it == cat.engines.end()) s.fail("engine", not_in_catalog(name, "engine", cat.engines, cat.engines_file));
  LiquidEngineSpec e = it->second;
  e.vacuum_thrust_n = s.number("vacuum_thrust_n", e.vacuum_thrust_n);
  e.vacuum_isp_s = s.number("vacuum_isp_s", e.vacuum_isp_s);
  e.nozzle_exit_area_m2 = s.number("nozzle_exit_area_m2", e.nozzle_exit_area_m2);
  return e;
}

/// One throttle event in exactly one form: a time window (start_s, duration_s), a Mach window
/// (start_mach, end_mach) or a dynamic-pressure window (above_dynamic_pressure_psf, psf at this
/// edge, Pa in the type); a key of a second form is refused, naming the first form's.
ThrottleEvent read_throttle_event(const TomlSection& e) {
  struct Form {
    ThrottleTrigger trigger;
    const char* keys[2];
    const char* text;
  };
  static constexpr Form kForms[] = {
      {ThrottleTrigger::Time, {"start_s", "duration_s"}, "a time window (start_s, duration_s)"},
      {ThrottleTrigger::Mach, {"start_mach", "end_mach"}, "a Mach window (start_mach, end_mach)"},
      {ThrottleTrigger::DynamicPressure, {"above_dynamic_pressure_psf", nullptr}, "a dynamic-pressure window (above_dynamic_pressure_psf)"},
  };
  const Form* form = nullptr;
  for (const Form& f : kForms) {
    for (const char* key : f.keys) {
      if (!key) continue;
      e.ignore(key);  // known in every form: one of another form given is refused here
      if (!e.has(key)) continue;
      if (form && form != &f) {
        e.fail(key, std::string("a throttle event has exactly one form: this one is ") + form->text +
                        ", so it takes no " + key + " (give " + f.text + " as an event of its own)");
      }
      form = &f;
    }
  }
  ThrottleEvent ev;
  ev.trigger = form ? form->trigger : ThrottleTrigger::Time;  // none given: start_s is reported missing
  switch (ev.trigger) {
    case ThrottleTrigger::Time:
      ev.start_s = e.number("start_s");
      ev.duration_s = e.number("duration_s");
      break;
    case ThrottleTrigger::Mach:
      ev.start_mach = e.number("start_mach");
      ev.end_mach = e.number("end_mach");
      break;
    case ThrottleTrigger::DynamicPressure:
      ev.above_dynamic_pressure_pa = e.number("above_dynamic_pressure_psf") * units::kPascalPerPsf;
      break;
  }
  ev.level = e.number("level");
  e.finish();
  return ev;
}

CoreStage read_stage(const TomlSection& s, const Catalog& cat) {
  CoreStage st;
  st.engines.engine = engine_with_overrides(s, cat);
  st.engines.engine_count = integer_number(s, "engine_count");
  st.engines.throttle = s.number("throttle", st.engines.throttle);
  const double propellant = s.number("propellant_mass_kg");
  if (s.has("inert_mass_kg") && s.has("inert_fraction")) {
    s.fail("inert_mass_kg", "give exactly one of inert_mass_kg or inert_fraction");
  }
  if (!s.has("inert_mass_kg") && !s.has("inert_fraction")) {
    s.fail("inert_mass_kg", "missing: give exactly one of inert_mass_kg or inert_fraction");
  }
  if (s.has("inert_fraction")) {
    st.inert_fraction = s.number("inert_fraction");
  } else {
    st.inert_mass_kg = s.number("inert_mass_kg");
  }
  st.set_propellant_mass(propellant);
  for (const TomlSection& e : s.section_array("throttle_events")) st.throttle_events.push_back(read_throttle_event(e));
  s.finish();
  return st;
}

BoosterSet read_boosters(const TomlSection& s, const Catalog& cat) {
  const std::string name = s.string("motor");
  const auto it = cat.boosters.find(name);
  if (it == cat.boosters.end()) s.fail("motor", not_in_catalog(name, "booster", cat.boosters, cat.boosters_file));
  BoosterSet b;
  b.motor = it->second;
  b.count = integer_number(s, "count");
  b.thrust_factor = s.number("thrust_factor", b.thrust_factor);
  b.burn_time_scale = s.number("burn_time_scale", b.burn_time_scale);
  b.motor.vacuum_isp_s = s.number("vacuum_isp_s", b.motor.vacuum_isp_s);
  b.motor.nozzle_exit_area_m2 = s.number("nozzle_exit_area_m2", b.motor.nozzle_exit_area_m2);
  b.motor.inert_mass_kg = s.number("inert_mass_kg", b.motor.inert_mass_kg);
  b.motor.diameter_m = s.number("diameter_m", b.motor.diameter_m);
  s.finish();
  return b;
}

/// An unpowered body (`unpowered = true`): mass and reference area only, stored as an all-payload
/// vehicle whose core cross-section is the reference area (kUnpoweredKeys maps its rules back).
Vehicle read_unpowered_body(const TomlSection& s) {
  for (const char* key : {"payload_mass_kg", "shroud_mass_kg", "core_diameter_m", "boosters", "stage1", "stage2"}) {
    if (s.has(key)) s.fail(key, "not allowed with unpowered = true (give mass_kg and reference_area_m2)");
  }
  Vehicle v;
  v.payload_mass_kg = s.number("mass_kg");
  const double area_m2 = s.number("reference_area_m2");
  v.core_diameter_m = area_m2 > 0 ? std::sqrt(4.0 * area_m2 / units::kPi) : area_m2;
  s.finish();
  return v;
}

Vehicle read_vehicle(const TomlSection& s, const Catalog& cat) {
  if (s.boolean("unpowered", false)) return read_unpowered_body(s);
  Vehicle v;
  v.payload_mass_kg = s.number("payload_mass_kg");
  v.shroud_mass_kg = s.number("shroud_mass_kg");
  v.core_diameter_m = s.number("core_diameter_m");
  if (auto b = s.optional_section("boosters")) v.boosters = read_boosters(*b, cat);
  if (auto st = s.optional_section("stage1")) v.stage1 = read_stage(*st, cat);
  if (auto st = s.optional_section("stage2")) v.stage2 = read_stage(*st, cat);
  if (!v.boosters && !v.stage1 && !v.stage2) {
    throw ConfigError(s.file().string() +
                      ": vehicle: needs at least one of boosters, stage1, stage2 (or unpowered = true "
                      "for a body without propulsion)");
  }
  s.finish();
  return v;
}

/// One pitch event. A secondary event may give `until_burnout = true` instead of duration_s: it then
/// ends at the vehicle's final burnout (resolved per flight, so it follows propellant changes); and
/// `start_after_s` instead of start_s: it then starts that long after the event before it ends.
PitchEvent read_pitch_event(const TomlSection& s, bool secondary) {
  PitchEvent e;
  if (secondary && s.has("start_after_s")) {  // chained: it follows the event before it
    if (s.has("start_s")) s.fail("start_s", "give start_s or start_after_s, not both");
    e.start_after_s = s.number("start_after_s");
  } else {
    e.start_s = s.number("start_s");
  }
  if (secondary) s.ignore("start_after_s");
  if (secondary) e.until_burnout = s.boolean("until_burnout", false);
  if (e.until_burnout && s.has("duration_s")) {
    s.fail("duration_s", "give duration_s or until_burnout = true, not both");
  }
  if (!e.until_burnout) e.duration_s = s.number("duration_s");
  e.rate_rad_s = s.number("rate_deg_s") * kDeg;
  s.finish();
  return e;
}

PitchProgram read_pitch(const TomlSection& s) {
  PitchProgram p;
  p.primary = read_pitch_event(s.section("primary"), false);
  for (const TomlSection& e : s.section_array("secondary")) p.secondary.push_back(read_pitch_event(e, true));
  p.realignment_rate_rad_s = s.number("realignment_rate_deg_s", p.realignment_rate_rad_s / kDeg) * kDeg;
  s.finish();
  return p;
}

IntegratorOptions read_integrator(const std::optional<TomlSection>& s, double& max_time_s) {
  IntegratorOptions o;
  if (!s) return o;
  const std::string method = choice(*s, "integrator", "method");
  o.method = method == "adaptive" ? IntegratorMethod::DormandPrince45 : IntegratorMethod::FixedRk4;
  // Defaults from the struct; ranges from IntegratorOptions::violation (one place for each).
  o.relative_tolerance = s->number("relative_tolerance", o.relative_tolerance);
  o.relative_tolerance_after_boosters = s->optional_number("relative_tolerance_after_boosters");
  o.position_tolerance_m = s->number("position_tolerance_m", o.position_tolerance_m);
  o.velocity_tolerance_m_s = s->number("velocity_tolerance_m_s", o.velocity_tolerance_m_s);
  o.mass_tolerance_kg = s->number("mass_tolerance_kg", o.mass_tolerance_kg);
  o.fixed_step_s = s->number("step_s", o.fixed_step_s);
  o.max_step_s = s->number("max_step_s", o.max_step_s);
  o.low_order_forced_steps = s->boolean("low_order_forced_steps", o.low_order_forced_steps);
  max_time_s = s->number("max_flight_time_s", max_time_s);
  s->finish();
  return o;
}

}  // namespace

void apply_override(toml::table& table, const std::string& assignment, const std::filesystem::path& file) {
  const auto eq = assignment.find('=');
  const auto bad = [&](const std::string& why) {
    throw ConfigError(file.string() + ": --set " + assignment + ": " + why);
  };
  if (eq == std::string::npos || eq == 0) bad("expected key.path=value");
  if (assignment.substr(0, eq) == "study.base") {
    bad("the base study cannot be set with --set (bases are merged before overrides): edit [study] base");
  }
  const std::vector<KeySegment> path = split_key_path(assignment.substr(0, eq), bad);
  const std::string value_text = assignment.substr(eq + 1);
  // Parse the value as TOML; a bare word that is not TOML becomes a string.
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value_text);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value_text}};
  }
  // Walk the path, creating tables as needed.
  toml::table* cur = &table;
  for (std::size_t n = 0; n < path.size(); ++n) {
    const KeySegment& seg = path[n];
    const bool last = n + 1 == path.size();
    if (seg.index) {
      toml::array* arr = (*cur)[seg.key].as_array();
      if (!arr || *seg.index >= arr->size()) bad("'" + seg.key + "' has no element " + std::to_string(*seg.index));
      if (last) {
        arr->replace(arr->cbegin() + static_cast<std::ptrdiff_t>(*seg.index), *parsed.get("v"));
        return;
      }
      cur = (*arr)[*seg.index].as_table();
      if (!cur) bad("element " + std::to_string(*seg.index) + " of '" + seg.key + "' is not a table");
    } else if (last) {
      cur->insert_or_assign(seg.key, *parsed.get("v"));
      return;
    } else {
      if (!cur->contains(seg.key)) cur->insert(seg.key, toml::table{});
      cur = (*cur)[seg.key].as_table();
      if (!cur) bad("'" + seg.key + "' is not a table");
    }
  }
}

Study build_study(toml::table table, const std::filesystem::path& file) {
  Study st;
  st.file = file;
  st.resolved = std::move(table);
  const TomlSection root(st.resolved, file, "");
  const TomlSection meta = root.section("study");
  st.name = meta.string("name");
  st.description = meta.string("description", "");
  meta.ignore("base");  // merged by load_study
  if (meta.has("remove")) {  // load_study consumes it while merging; here it can only come from --set
    meta.fail("remove", "edits the base while a study file is merged; it cannot be given with --set");
  }
  meta.ignore("remove");
  meta.finish();

  // An unpowered body needs no engine catalog and aims at no target; it must start in the air.
  const TomlSection vehicle_s = root.section("vehicle");
  const bool unpowered = vehicle_s.boolean("unpowered", false);
  Catalog cat;
  if (const auto cat_s = unpowered ? root.optional_section("catalog") : root.section("catalog")) {
    cat.engines_file = cat_s->existing_file("engines");
    cat.boosters_file = cat_s->existing_file("boosters");
    cat_s->finish();
    cat.engines = read_engine_catalog(cat.engines_file);
    cat.boosters = read_booster_catalog(cat.boosters_file);
  }

  FlightConfig& fc = st.flight;
  if (const auto planet = root.optional_section("planet")) fc.planet = read_planet(*planet);
  fc.atmosphere = read_atmosphere(root.optional_section("atmosphere"));
  if (const auto wind = root.optional_section("wind")) read_wind(*wind, fc);

  // Start: on the pad ([launch_site], flown with a [pitch] program) or in the air ([initial_state]).
  if (root.has("launch_site") == root.has("initial_state")) {
    throw ConfigError(file.string() + ": give exactly one of [launch_site] (a pad launch) or "
                      "[initial_state] (a flight that starts in the air)");
  }
  if (const auto air = root.optional_section("initial_state")) {
    fc.initial_state = read_initial_state(*air);
    if (root.has("pitch")) {
      throw ConfigError(file.string() + ": pitch: not allowed with [initial_state]: a flight from a given "
                        "state has no vertical rise and follows its Earth-relative velocity");
    }
  } else {
    const TomlSection site = root.section("launch_site");
    fc.site.geocentric_latitude_rad = site.number("geocentric_latitude_deg") * kDeg;
    fc.site.longitude_rad = site.number("longitude_deg") * kDeg;
    fc.site.azimuth_rad = site.number("azimuth_deg") * kDeg;
    fc.site.altitude_m = site.number("altitude_m", fc.site.altitude_m);
    site.finish();
    if (unpowered) vehicle_s.fail("unpowered", "an unpowered body cannot lift off: give an [initial_state]");
    fc.pitch = read_pitch(root.section("pitch"));
  }

  if (const auto target = unpowered ? root.optional_section("target") : root.section("target")) {
    fc.target.altitude_m = target->number("altitude_m");
    target->finish();
  }

  if (auto tol = root.optional_section("tolerances")) {
    SuccessTolerances& t = fc.tolerances;
    t.altitude_fraction = tol->number("altitude_fraction", t.altitude_fraction);
    t.velocity_fraction = tol->number("velocity_fraction", t.velocity_fraction);
    t.flight_path_angle_rad = edge_number(*tol, "flight_path_angle_deg", kDeg, t.flight_path_angle_rad);
    t.partial_fpa_min_rad = edge_number(*tol, "partial_fpa_min_deg", kDeg, t.partial_fpa_min_rad);
    t.partial_fpa_max_rad = edge_number(*tol, "partial_fpa_max_deg", kDeg, t.partial_fpa_max_rad);
    tol->finish();
  }
  if (auto lim = root.optional_section("limits")) {
    StructuralLimits& l = fc.limits;
    l.max_dynamic_pressure_pa =
        edge_number(*lim, "max_dynamic_pressure_psf", units::kPascalPerPsf, l.max_dynamic_pressure_pa);
    l.max_angle_of_attack_rad = edge_number(*lim, "max_angle_of_attack_deg", kDeg, l.max_angle_of_attack_rad);
    l.angle_of_attack_ceiling_m = lim->number("angle_of_attack_ceiling_m", l.angle_of_attack_ceiling_m);
    l.max_q_alpha_pa_rad =
        edge_number(*lim, "max_q_alpha_deg_psf", units::kPascalPerPsf * kDeg, l.max_q_alpha_pa_rad);
    l.max_axial_acceleration_g = lim->optional_number("max_axial_acceleration_g");
    lim->finish();
  }
  fc.aerodynamics = read_aerodynamics(root.section("aerodynamics"));
  fc.vehicle = read_vehicle(vehicle_s, cat);
  const std::optional<TomlSection> integrator_s = root.optional_section("integrator");
  fc.integrator = read_integrator(integrator_s, fc.max_flight_time_s);
  if (auto sh = root.optional_section("shroud")) {
    fc.shroud.jettison_heating_w_m2 = edge_number(*sh, "jettison_heating_btu_ft2_s", units::kWattPerM2PerBtuPerFt2S,
                                                  fc.shroud.jettison_heating_w_m2);
    fc.shroud.heating_k_factor = sh->number("heating_k_factor", fc.shroud.heating_k_factor);
    sh->finish();
  }
  if (auto gs = root.optional_section("guidance")) {
    GuidanceConfig& g = fc.guidance;
    g.mode = choice(*gs, "guidance", "mode") == "upfg" ? GuidanceMode::Upfg : GuidanceMode::OpenLoop;
    if (!g.closed_loop()) {
      for (const char* key : {"start", "start_s", "cycle_s", "terminal_s", "inclination_deg"}) {
        if (gs->has(key)) gs->fail(key, "only with mode = \"upfg\" (the open loop flies the pitch program)");
      }
    }
    const std::string start = choice(*gs, "guidance", "start");
    g.start = start == "booster_separation" ? GuidanceStart::BoosterSeparation
              : start == "stage_separation" ? GuidanceStart::StageSeparation
              : start == "time"             ? GuidanceStart::Time
                                            : GuidanceStart::ShroudJettison;
    if (g.start == GuidanceStart::Time) {
      g.start_s = gs->number("start_s");
    } else {
      gs->ignore("start_s");
      if (gs->has("start_s")) gs->fail("start_s", "only with start = \"time\" (start is \"" + start + "\")");
    }
    g.cycle_s = gs->number("cycle_s", g.cycle_s);
    g.terminal_s = gs->number("terminal_s", g.terminal_s);
    if (const auto i = gs->optional_number("inclination_deg")) g.inclination_rad = *i * kDeg;
    gs->finish();
  }
  if (auto out = root.optional_section("output")) {
    st.output.history_interval_s = out->number("history_interval_s", st.output.history_interval_s);
    out->finish();
  }
  root.optional_section("sweep");     // read by the sweep engine (io/study/sweep_spec.hpp)
  root.optional_section("optimize");  // read by the optimizer (io/study/optimize_spec.hpp)
  root.optional_section("montecarlo");   // read by Monte Carlo runs (io/study/montecarlo_spec.hpp)
  root.optional_section("dispersions");
  root.finish();
  // Every value read: the types state their rules, the study maps a broken one to its key.
  if (unpowered) root.fail_on(prefixed("vehicle", fc.vehicle.violation()), kUnpoweredKeys);
  root.fail_on(fc.violation(), kEdgeKeys);
  root.fail_on(prefixed("output", st.output.violation(fc.max_flight_time_s)));
  return st;
}

namespace {

/// Keys whose values are file paths, relative to the file that states them.
/// (An array of paths, as [wind] profiles, has each element rewritten.)
constexpr std::array<std::pair<const char*, const char*>, 9> kPathKeys{{
    {"aerodynamics", "drag_alpha_table"},
    {"wind", "profiles"},
    {"catalog", "engines"}, {"catalog", "boosters"}, {"atmosphere", "table"}, {"wind", "table"},
    {"aerodynamics", "drag_table"}, {"aerodynamics", "cl_alpha_table"}, {"aerodynamics", "lift_table"},
}};

/// Rewrites the path keys of `table` to absolute paths, so the table means the same wherever it
/// is merged or recorded.
void absolutize_paths(toml::table& table, const std::filesystem::path& file) {
  for (const auto& [section, key] : kPathKeys) {
    toml::table* t = table[section].as_table();
    if (!t) continue;
    const auto absolute = [&](const std::string& v) {
      return std::filesystem::absolute(file.parent_path() / v).lexically_normal().string();
    };
    if (const auto v = (*t)[key].value<std::string>()) {
      t->insert_or_assign(key, absolute(*v));
    } else if (toml::array* list = (*t)[key].as_array()) {
      for (std::size_t i = 0; i < list->size(); ++i) {
        if (const auto e = (*list)[i].value<std::string>()) list->replace(list->cbegin() + std::ptrdiff_t(i), absolute(*e));
      }
    }
  }
}

/// Deep merge: tables merge key by key, anything else in `over` replaces `base`.
void merge_into(toml::table& base, const toml::table& over) {
  for (const auto& [k, v] : over) {
    toml::table* bt = base[k].as_table();
    if (bt && v.is_table()) {
      merge_into(*bt, *v.as_table());
    } else {
      base.insert_or_assign(k, v);
    }
  }
}

/// Deletes `path` (a table key or an array element) from `table`; false if it is not there.
bool erase_key_path(toml::table& table, const std::vector<KeySegment>& path) {
  toml::table* cur = &table;
  for (std::size_t n = 0; n < path.size(); ++n) {
    const KeySegment& seg = path[n];
    const bool last = n + 1 == path.size();
    if (!cur->contains(seg.key)) return false;
    if (!seg.index) {
      if (last) return cur->erase(seg.key) > 0;
      cur = (*cur)[seg.key].as_table();
    } else {
      toml::array* arr = (*cur)[seg.key].as_array();
      if (!arr || *seg.index >= arr->size()) return false;
      if (last) {
        arr->erase(arr->cbegin() + static_cast<std::ptrdiff_t>(*seg.index));
        return true;
      }
      cur = (*arr)[*seg.index].as_table();
    }
    if (!cur) return false;
  }
  return false;
}

/// Applies `[study] remove = [...]` of `file` to the merged `base` (from `base_file`): each entry is
/// a key path of the base, deleted before `file`'s own tables merge over it, so a variant can drop
/// a table, a sweep axis, the boosters or a pitch event, not only override values.
void remove_from_base(toml::table& base, const toml::table& meta, const std::filesystem::path& file,
                      const std::filesystem::path& base_file) {
  const toml::node* node = meta.get("remove");
  if (!node) return;
  const TomlSection s(meta, file, "study");
  const toml::array* list = node->as_array();
  if (!list) s.fail("remove", "expected an array of key paths, e.g. [\"vehicle.boosters\"]");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const auto path = (*list)[i].value<std::string>();
    const std::string where = file.string() + ": study.remove[" + std::to_string(i) + "]";
    if (!path) throw ConfigError(where + ": expected a key path string");
    const auto bad = [&](const std::string& why) {
      throw ConfigError(where + " = \"" + *path + "\": " + why);
    };
    if (!erase_key_path(base, split_key_path(*path, bad))) {
      bad("not in the base study " + base_file.string() + " (nothing to remove)");
    }
  }
}

/// Parses `file` and, if its [study] names a `base` study, the chain of bases (child wins), each
/// child's `remove` list applied to its merged base first.
/// Forgets the origin of each axis `merged` no longer has (removed by a `remove` list).
void forget_removed_axes(const toml::table& merged, std::map<std::string, std::filesystem::path>& origins) {
  const toml::table* axes = merged["sweep"]["axes"].as_table();
  for (auto it = origins.begin(); it != origins.end();) {
    it = axes && axes->contains(it->first) ? std::next(it) : origins.erase(it);
  }
}

/// The resolved table of `file` (its bases merged under it); `axis_origins` gets the file each
/// [sweep.axes] key comes from.
toml::table read_with_bases(const std::filesystem::path& file, int depth,
                            std::map<std::string, std::filesystem::path>& axis_origins) {
  toml::table table = parse_toml_file(file);
  // This file's own axes (before a base is merged under them).
  std::vector<std::string> own_axes;
  if (const toml::table* axes = table["sweep"]["axes"].as_table()) {
    for (const auto& [key, node] : *axes) own_axes.emplace_back(key.str());
  }
  // A base's relative paths are relative to the base; the study's own stay as written (so
  // messages show the user's text) and resolve relative to the study file.
  if (depth > 0) absolutize_paths(table, file);
  toml::table* meta = table["study"].as_table();
  const toml::node* base_node = meta ? meta->get("base") : nullptr;
  if (base_node && (!base_node->is_string() || base_node->value<std::string>()->empty())) {
    throw ConfigError(file.string() + ": study.base: expected the path of a base study file (a non-empty string)");
  }
  const auto base = base_node ? base_node->value<std::string>() : std::nullopt;
  if (!base) {
    for (const std::string& key : own_axes) axis_origins[key] = file;
    if (meta && meta->contains("remove")) {
      TomlSection(*meta, file, "study").fail("remove", "needs study.base: there is no base study to remove from");
    }
    return table;
  }
  if (depth >= 8) throw ConfigError(file.string() + ": study.base: more than 8 levels of base studies (a cycle?)");
  const std::filesystem::path base_file = file.parent_path() / *base;
  if (const std::string why = unreadable_reason(base_file); !why.empty()) {
    throw ConfigError(file.string() + ": study.base = \"" + *base + "\": " + base_file.string() + " " + why);
  }
  toml::table merged = read_with_bases(base_file, depth + 1, axis_origins);
  remove_from_base(merged, *meta, file, base_file);
  meta->erase("remove");
  merge_into(merged, table);
  merged["study"].as_table()->erase("base");
  forget_removed_axes(merged, axis_origins);
  for (const std::string& key : own_axes) axis_origins[key] = file;
  return merged;
}

/// The number at key path `path` of `table` (TOML syntax), if it has one.
std::optional<double> number_at(const toml::table& table, const std::string& path) {
  const auto bad = [](const std::string&) { throw std::logic_error("number_at: malformed path"); };
  const toml::node* node = &table;
  for (const KeySegment& seg : split_key_path(path, bad)) {
    const toml::table* t = node->as_table();
    node = t ? t->get(seg.key) : nullptr;
    if (node && seg.index) {
      const toml::array* a = node->as_array();
      node = a && *seg.index < a->size() ? a->get(*seg.index) : nullptr;
    }
    if (!node) return std::nullopt;
  }
  return node->value<double>();
}

/// The key paths a plausibility rule's pattern stands for in `table` ('#': stage 1 and 2, '[i]':
/// each element of that array).
std::vector<std::string> expanded(const std::string& pattern, const toml::table& table) {
  if (const auto hash = pattern.find('#'); hash != std::string::npos) {
    std::vector<std::string> out;
    for (const char* n : {"1", "2"}) {
      for (auto& p : expanded(std::string(pattern).replace(hash, 1, n), table)) out.push_back(std::move(p));
    }
    return out;
  }
  if (const auto i = pattern.find("[i]"); i != std::string::npos) {
    const auto bad = [](const std::string&) { throw std::logic_error("expanded: malformed path"); };
    const toml::node* node = &table;
    for (const KeySegment& seg : split_key_path(pattern.substr(0, i), bad)) {
      node = node && node->as_table() ? node->as_table()->get(seg.key) : nullptr;
    }
    std::vector<std::string> out;
    const toml::array* array = node ? node->as_array() : nullptr;
    for (std::size_t k = 0; array && k < array->size(); ++k) {
      out.push_back(pattern.substr(0, i) + "[" + std::to_string(k) + "]" + pattern.substr(i + 3));
    }
    return out;
  }
  return {pattern};
}

/// Warnings (not errors) on a loaded study: values outside the plausibility rules
/// (io/study/study_schema.hpp), and sweep axes inherited from a base beside the study's own.
std::vector<std::string> study_warnings(const Study& st) {
  std::vector<std::string> warnings;
  for (const Plausibility& rule : plausibility_rules()) {
    for (const std::string& path : expanded(rule.path, st.resolved)) {
      const auto v = number_at(st.resolved, path);
      if (v && (*v < rule.low || *v > rule.high)) {
        warnings.push_back(st.file.string() + ": " + path + " = " + number_text(*v) + ": implausible: " + rule.why);
      }
    }
  }
  const toml::table* axes = st.resolved["sweep"]["axes"].as_table();
  if (!st.inherited_axes.empty() && axes && axes->size() > st.inherited_axes.size()) {
    std::string names;
    for (const auto& [key, origin] : st.inherited_axes) names += (names.empty() ? "" : ", ") + key;
    warnings.push_back(st.file.string() + ": sweep.axes: " + std::to_string(st.inherited_axes.size()) +
                       " of its axes come from the base study " + st.inherited_axes.begin()->second.string() +
                       " (" + names + ") and are swept beside this study's own; to sweep only its own, "
                       "remove them ([study] remove = [\"sweep.axes\"] before stating its axes)");
  }
  return warnings;
}

}  // namespace

Study load_study(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  std::map<std::string, std::filesystem::path> axis_origins;
  toml::table table = read_with_bases(file, 0, axis_origins);
  for (const auto& o : overrides) apply_override(table, o, file);
  Study st = build_study(std::move(table), file);
  for (const auto& [key, origin] : axis_origins) {
    if (origin != file) st.inherited_axes.emplace(key, origin);
  }
  st.warnings = study_warnings(st);
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  st.text = ss.str();
  st.overrides = overrides;
  return st;
}

std::string resolved_text(const Study& study) {
  toml::table t = study.resolved;
  absolutize_paths(t, study.file);  // location-independent record
  std::ostringstream os;
  os << toml::toml_formatter(t);
  return os.str();
}

}  // namespace theo
