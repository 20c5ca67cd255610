#include "io/study.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/core/config_error.hpp"
#include "io/atmosphere_csv.hpp"
#include "io/catalog.hpp"
#include "io/csv_table.hpp"
#include "io/toml_section.hpp"

namespace theo {

namespace {

constexpr double kDeg = units::kRadPerDeg;

bool is_throttle(double v) { return v > 0.0 && v <= 1.2; }
bool is_latitude_deg(double v) { return v >= -90.0 && v <= 90.0; }
bool is_longitude_deg(double v) { return v >= -180.0 && v <= 360.0; }
bool is_azimuth_deg(double v) { return v >= 0.0 && v < 360.0; }
bool is_angle_90_deg(double v) { return v > 0.0 && v <= 90.0; }

Planet read_planet(const std::optional<TomlSection>& s) {
  if (!s) return Planet(wgs84_constants(), GravityModelKind::CentralJ2);
  const std::string constants = s->choice("constants", {"wgs84", "thesis_table_2_2"}, "wgs84");
  const std::string shape = s->choice("shape", {"ellipsoid", "sphere"}, "ellipsoid");
  const std::string gravity = s->choice("gravity", {"j2", "inverse_square", "thesis_inverse_square"}, "j2");
  const bool rotating = s->boolean("rotating", true);
  s->finish();
  PlanetConstants c = constants == "wgs84" ? wgs84_constants() : thesis_table_2_2_constants();
  if (shape == "sphere") c = spherical(c);
  if (gravity == "inverse_square") c = without_j2(c);
  if (!rotating) c = non_rotating(c);
  return Planet(c, gravity == "thesis_inverse_square" ? GravityModelKind::ThesisInverseSquare
                                                      : GravityModelKind::CentralJ2);
}

InitialState read_initial_state(const TomlSection& s) {
  InitialState st;
  st.geodetic_latitude_rad = s.number_where("geodetic_latitude_deg", is_latitude_deg, "in [-90, 90]") * kDeg;
  st.longitude_rad = s.number_where("longitude_deg", is_longitude_deg, "in [-180, 360]") * kDeg;
  st.geodetic_altitude_m =
      s.number_where("geodetic_altitude_m", is_non_negative, ">= 0 (at or above the ellipsoid)");
  st.velocity_north_m_s = s.number("velocity_north_m_s");
  st.velocity_east_m_s = s.number("velocity_east_m_s");
  st.velocity_down_m_s = s.number("velocity_down_m_s");
  s.finish();
  return st;
}

AtmosphereModel read_atmosphere(const std::optional<TomlSection>& s) {
  if (!s) return AtmosphereModel{};
  const std::string model = s->choice("model", {"us76", "table"}, "us76");
  s->ignore("table");
  AtmosphereModel out;
  if (model == "table") out = AtmosphereModel(read_table_atmosphere(s->existing_file("table")));
  s->finish();
  return out;
}

/// Drag coefficient vs Mach: a CSV `drag_table`, or one constant `drag_coefficient` (a table of
/// one row, clamped: the same lookup).
Table1D read_drag(const TomlSection& s) {
  if (s.has("drag_table") == s.has("drag_coefficient")) {
    s.fail("drag_table", "give exactly one of drag_table (CSV of cd vs mach) or drag_coefficient");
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
  const std::string lift = s.choice("lift", {"none", "cl_alpha", "table"});
  s.ignore("cl_alpha_table");
  s.ignore("lift_table");
  Aerodynamics out(cd);
  if (lift == "cl_alpha") {
    out = Aerodynamics(cd, table_from_csv(s.existing_file("cl_alpha_table"), "mach", "cl_alpha_per_deg"));
  } else if (lift == "table") {
    // Long format on a full rectangular grid: one row per (mach, alpha_deg).
    const auto file = s.existing_file("lift_table");
    const CsvTable t = read_csv(file, {"mach", "alpha_deg", "cl"});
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
    out = Aerodynamics(cd, LiftTable2D(mach, alpha, t.column("cl"), file.string()));
  }
  s.finish();
  return out;
}

LiquidEngineSpec engine_with_overrides(const TomlSection& s, const Catalog& cat) {
  const std::string name = s.string("engine");
  const auto it = cat.engines.find(name);
  if (it == cat.engines.end()) {
    s.fail("engine", "not in the engine catalog " + cat.engines_file.string());
  }
  LiquidEngineSpec e = it->second;
  e.vacuum_thrust_n = s.number_where("vacuum_thrust_n", e.vacuum_thrust_n, is_positive, "> 0");
  e.vacuum_isp_s = s.number_where("vacuum_isp_s", e.vacuum_isp_s, is_positive, "> 0");
  e.nozzle_exit_area_m2 = s.number_where("nozzle_exit_area_m2", e.nozzle_exit_area_m2, is_non_negative, ">= 0");
  return e;
}

CoreStage read_stage(const TomlSection& s, const Catalog& cat) {
  CoreStage st;
  st.engines.engine = engine_with_overrides(s, cat);
  st.engines.engine_count = static_cast<int>(s.integer_at_least("engine_count", 1));
  st.engines.throttle = s.number_where("throttle", 1.0, is_throttle, "in (0, 1.2]");
  const double propellant = s.number_where("propellant_mass_kg", is_positive, "> 0");
  if (s.has("inert_mass_kg") && s.has("inert_fraction")) {
    s.fail("inert_mass_kg", "give exactly one of inert_mass_kg or inert_fraction");
  }
  if (!s.has("inert_mass_kg") && !s.has("inert_fraction")) {
    s.fail("inert_mass_kg", "missing: give exactly one of inert_mass_kg or inert_fraction");
  }
  if (s.has("inert_fraction")) {
    st.inert_fraction = s.number_where("inert_fraction", is_fraction_open, "in (0, 1)");
  } else {
    st.inert_mass_kg = s.number_where("inert_mass_kg", is_non_negative, ">= 0");
  }
  st.set_propellant_mass(propellant);
  s.finish();
  return st;
}

BoosterSet read_boosters(const TomlSection& s, const Catalog& cat) {
  const std::string name = s.string("motor");
  const auto it = cat.boosters.find(name);
  if (it == cat.boosters.end()) s.fail("motor", "not in the booster catalog " + cat.boosters_file.string());
  BoosterSet b;
  b.motor = it->second;
  b.count = static_cast<int>(s.integer_at_least("count", 1));
  b.thrust_factor = s.number_where("thrust_factor", 1.0, is_positive, "> 0");
  b.burn_time_scale = s.number_where("burn_time_scale", 1.0, is_positive, "> 0");
  b.motor.vacuum_isp_s = s.number_where("vacuum_isp_s", b.motor.vacuum_isp_s, is_positive, "> 0");
  b.motor.nozzle_exit_area_m2 =
      s.number_where("nozzle_exit_area_m2", b.motor.nozzle_exit_area_m2, is_non_negative, ">= 0");
  b.motor.inert_mass_kg = s.number_where("inert_mass_kg", b.motor.inert_mass_kg, is_non_negative, ">= 0");
  b.motor.diameter_m = s.number_where("diameter_m", b.motor.diameter_m, is_positive, "> 0");
  s.finish();
  return b;
}

/// An unpowered body (`unpowered = true`): mass and reference area only, stored as an all-payload
/// vehicle whose core cross-section is the reference area.
Vehicle read_unpowered_body(const TomlSection& s) {
  for (const char* key : {"payload_mass_kg", "shroud_mass_kg", "core_diameter_m", "boosters", "stage1", "stage2"}) {
    if (s.has(key)) s.fail(key, "not allowed with unpowered = true (give mass_kg and reference_area_m2)");
  }
  Vehicle v;
  v.payload_mass_kg = s.number_where("mass_kg", is_positive, "> 0");
  const double area_m2 = s.number_where("reference_area_m2", is_positive, "> 0");
  v.core_diameter_m = std::sqrt(4.0 * area_m2 / units::kPi);
  s.finish();
  return v;
}

Vehicle read_vehicle(const TomlSection& s, const Catalog& cat) {
  if (s.boolean("unpowered", false)) return read_unpowered_body(s);
  Vehicle v;
  v.payload_mass_kg = s.number_where("payload_mass_kg", is_non_negative, ">= 0");
  v.shroud_mass_kg = s.number_where("shroud_mass_kg", is_non_negative, ">= 0");
  v.core_diameter_m = s.number_where("core_diameter_m", is_positive, "> 0");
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

PitchEvent read_pitch_event(const TomlSection& s) {
  PitchEvent e;
  e.start_s = s.number_where("start_s", is_non_negative, ">= 0");
  e.duration_s = s.number_where("duration_s", is_positive, "> 0");
  e.rate_rad_s = s.number("rate_deg_s") * kDeg;
  s.finish();
  return e;
}

PitchProgram read_pitch(const TomlSection& s) {
  PitchProgram p;
  p.primary = read_pitch_event(s.section("primary"));
  const std::vector<TomlSection> secondary = s.section_array("secondary");
  for (const TomlSection& e : secondary) p.secondary.push_back(read_pitch_event(e));
  if (const int i = p.first_overlap(); i >= 0) {
    const std::string previous = i == 0 ? s.key_path("primary") : s.key_path("secondary[" + std::to_string(i - 1) + "]");
    const double previous_end = i == 0 ? p.primary.end_s() : p.secondary[i - 1].end_s();
    throw ConfigError(s.file().string() + ": " + secondary[i].key_path("start_s") + " = " +
                      std::to_string(p.secondary[i].start_s) + ": must be >= the end of " + previous + " (" +
                      std::to_string(previous_end) + " s): events may not overlap");
  }
  s.finish();
  return p;
}

IntegratorOptions read_integrator(const std::optional<TomlSection>& s, double& max_time_s) {
  IntegratorOptions o;
  if (!s) return o;
  const std::string method = s->choice("method", {"adaptive", "rk4"}, "adaptive");
  o.method = method == "adaptive" ? IntegratorMethod::DormandPrince45 : IntegratorMethod::FixedRk4;
  // Defaults from the struct; ranges from IntegratorOptions::validate (one place for each).
  o.relative_tolerance = s->number("relative_tolerance", o.relative_tolerance);
  o.position_tolerance_m = s->number("position_tolerance_m", o.position_tolerance_m);
  o.velocity_tolerance_m_s = s->number("velocity_tolerance_m_s", o.velocity_tolerance_m_s);
  o.mass_tolerance_kg = s->number("mass_tolerance_kg", o.mass_tolerance_kg);
  o.fixed_step_s = s->number("step_s", o.fixed_step_s);
  o.max_step_s = s->number("max_step_s", o.max_step_s);
  max_time_s = s->number_where("max_flight_time_s", max_time_s, is_positive, "> 0");
  if (const auto v = o.violation()) {
    const std::string field = v->field;
    s->fail(field == "fixed_step_s" ? "step_s" : field, std::string("must be ") + v->constraint);
  }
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
  const std::string path = assignment.substr(0, eq);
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
  std::size_t pos = 0;
  while (true) {
    const std::size_t dot = path.find('.', pos);
    std::string seg = path.substr(pos, dot == std::string::npos ? std::string::npos : dot - pos);
    if (seg.empty()) bad("empty key in path");
    std::optional<std::size_t> index;
    if (const auto lb = seg.find('['); lb != std::string::npos) {
      if (seg.back() != ']') bad("malformed index in '" + seg + "'");
      try {
        index = std::stoul(seg.substr(lb + 1, seg.size() - lb - 2));
      } catch (const std::exception&) {
        bad("malformed index in '" + seg + "'");
      }
      seg = seg.substr(0, lb);
    }
    const bool last = dot == std::string::npos;
    if (index) {
      toml::array* arr = (*cur)[seg].as_array();
      if (!arr || *index >= arr->size()) bad("'" + seg + "' has no element " + std::to_string(*index));
      toml::node& elem = (*arr)[*index];
      if (last) {
        arr->replace(arr->cbegin() + static_cast<std::ptrdiff_t>(*index), *parsed.get("v"));
        return;
      }
      cur = elem.as_table();
      if (!cur) bad("element " + std::to_string(*index) + " of '" + seg + "' is not a table");
    } else if (last) {
      cur->insert_or_assign(seg, *parsed.get("v"));
      return;
    } else {
      if (!cur->contains(seg)) cur->insert(seg, toml::table{});
      cur = (*cur)[seg].as_table();
      if (!cur) bad("'" + seg + "' is not a table");
    }
    pos = dot + 1;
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
  fc.planet = read_planet(root.optional_section("planet"));
  fc.atmosphere = read_atmosphere(root.optional_section("atmosphere"));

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
    fc.site.geocentric_latitude_rad =
        site.number_where("geocentric_latitude_deg", is_latitude_deg, "in [-90, 90]") * kDeg;
    fc.site.longitude_rad = site.number_where("longitude_deg", is_longitude_deg, "in [-180, 360]") * kDeg;
    fc.site.azimuth_rad = site.number_where("azimuth_deg", is_azimuth_deg, "in [0, 360)") * kDeg;
    site.finish();
    if (unpowered) vehicle_s.fail("unpowered", "an unpowered body cannot lift off: give an [initial_state]");
    fc.pitch = read_pitch(root.section("pitch"));
  }

  if (const auto target = unpowered ? root.optional_section("target") : root.section("target")) {
    fc.target.altitude_m = target->number_where("altitude_m", is_positive, "> 0");
    target->finish();
  }

  if (auto tol = root.optional_section("tolerances")) {
    SuccessTolerances& t = fc.tolerances;
    t.altitude_fraction = tol->number_where("altitude_fraction", t.altitude_fraction, is_fraction_open, "in (0, 1)");
    t.velocity_fraction = tol->number_where("velocity_fraction", t.velocity_fraction, is_fraction_open, "in (0, 1)");
    t.flight_path_angle_rad =
        tol->number_where("flight_path_angle_deg", 0.5, is_angle_90_deg, "in (0, 90]") * kDeg;
    t.partial_fpa_min_rad = tol->number("partial_fpa_min_deg", -2.0) * kDeg;
    t.partial_fpa_max_rad = tol->number("partial_fpa_max_deg", 5.0) * kDeg;
    if (!(t.partial_fpa_min_rad < t.partial_fpa_max_rad)) {
      tol->fail("partial_fpa_max_deg", "must be greater than partial_fpa_min_deg");
    }
    tol->finish();
  }
  if (auto lim = root.optional_section("limits")) {
    StructuralLimits& l = fc.limits;
    l.max_dynamic_pressure_pa =
        lim->number_where("max_dynamic_pressure_psf", 800.0, is_positive, "> 0") * units::kPascalPerPsf;
    l.max_angle_of_attack_rad = lim->number_where("max_angle_of_attack_deg", 6.0, is_angle_90_deg, "in (0, 90]") * kDeg;
    l.angle_of_attack_ceiling_m = lim->number_where("angle_of_attack_ceiling_m", 100000.0, is_positive, "> 0");
    l.max_q_alpha_pa_rad = lim->number_where("max_q_alpha_deg_psf", 4800.0, is_positive, "> 0") *
                           units::kPascalPerPsf * kDeg;
    lim->finish();
  }
  fc.aerodynamics = read_aerodynamics(root.section("aerodynamics"));
  fc.vehicle = read_vehicle(vehicle_s, cat);
  fc.integrator = read_integrator(root.optional_section("integrator"), fc.max_flight_time_s);
  if (auto sh = root.optional_section("shroud")) {
    fc.shroud_jettison_heating_w_m2 =
        sh->number_where("jettison_heating_btu_ft2_s", 0.1, is_positive, "> 0") * units::kWattPerM2PerBtuPerFt2S;
    fc.heating_k_factor = sh->number_where("heating_k_factor", 2.0, is_positive, "> 0");
    sh->finish();
  }
  if (auto out = root.optional_section("output")) {
    st.history_interval_s = out->number_where("history_interval_s", 1.0, is_positive, "> 0");
    out->finish();
  }
  root.optional_section("sweep");  // read by the sweep engine
  root.finish();
  return st;
}

namespace {

/// Keys whose values are file paths, relative to the file that states them.
constexpr std::array<std::pair<const char*, const char*>, 6> kPathKeys{{
    {"catalog", "engines"}, {"catalog", "boosters"}, {"atmosphere", "table"},
    {"aerodynamics", "drag_table"}, {"aerodynamics", "cl_alpha_table"}, {"aerodynamics", "lift_table"},
}};

/// Rewrites the path keys of `table` to absolute paths, so the table means the same wherever it
/// is merged or recorded.
void absolutize_paths(toml::table& table, const std::filesystem::path& file) {
  for (const auto& [section, key] : kPathKeys) {
    toml::table* t = table[section].as_table();
    if (!t) continue;
    if (const auto v = (*t)[key].value<std::string>()) {
      t->insert_or_assign(key, std::filesystem::absolute(file.parent_path() / *v).lexically_normal().string());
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

/// Parses `file` and, if its [study] names a `base` study, the chain of bases (child wins).
toml::table read_with_bases(const std::filesystem::path& file, int depth) {
  toml::table table = parse_toml_file(file);
  // A base's relative paths are relative to the base; the study's own stay as written (so
  // messages show the user's text) and resolve relative to the study file.
  if (depth > 0) absolutize_paths(table, file);
  const toml::table* meta = table["study"].as_table();
  const auto base = meta ? (*meta)["base"].value<std::string>() : std::nullopt;
  if (!base) return table;
  if (depth >= 8) throw ConfigError(file.string() + ": study.base: more than 8 levels of base studies (a cycle?)");
  const std::filesystem::path base_file = file.parent_path() / *base;
  toml::table merged = read_with_bases(base_file, depth + 1);
  merge_into(merged, table);
  merged["study"].as_table()->erase("base");
  return merged;
}

}  // namespace

Study load_study(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  toml::table table = read_with_bases(file, 0);
  for (const auto& o : overrides) apply_override(table, o, file);
  Study st = build_study(std::move(table), file);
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
