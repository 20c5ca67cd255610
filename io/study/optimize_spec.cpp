#include "io/study/optimize_spec.hpp"

#include <cmath>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"
#include "engine/flight/flight.hpp"
#include "engine/flight/flight_result_columns.hpp"
#include "io/study/toml_section.hpp"

namespace theo {

namespace {

bool is_result_column(const std::string& name) {
  for (const ResultColumn& c : result_columns()) {
    if (name == c.name) return true;
  }
  return false;
}

DesignObjective read_objective(const TomlSection& s, const OptimizeSpec& spec) {
  const std::string text = s.string("objective", to_string(DesignObjective{}));
  DesignObjective obj;
  if (text == "none") {
    obj.sense = ObjectiveSense::None;
    return obj;
  }
  const auto space = text.find(' ');
  const std::string sense = text.substr(0, space);
  if (space == std::string::npos || (sense != "minimize" && sense != "maximize")) {
    s.fail("objective", "expected \"minimize <quantity>\", \"maximize <quantity>\" or \"none\"");
  }
  obj.sense = sense == "minimize" ? ObjectiveSense::Minimize : ObjectiveSense::Maximize;
  obj.quantity = canonical_design_key(text.substr(space + 1));
  if (!spec.design.variables.index_of(obj.quantity) && !is_result_column(obj.quantity)) {
    s.fail("objective", "\"" + obj.quantity +
                            "\" is neither a result column (e.g. glow_kg) nor a key of optimize.variables");
  }
  return obj;
}

/// The variables table: continuous keys give intervals, integer keys enumerations (their values
/// checked here, where the file's array is at hand; the intervals by FlightDesignSpec::violation).
void read_variables(const Study& study, const TomlSection& vs, const toml::table& table, OptimizeSpec& spec) {
  std::vector<DesignDimension> continuous, integers;
  for (const auto& [key_node, node] : table) {
    const std::string key(key_node.str());
    const std::string path = vs.key_path(key);
    const std::string canonical = canonical_design_key(key);
    const auto fail = [&](const std::string& why) { throw ConfigError(study.file.string() + ": " + path + ": " + why); };
    for (const auto* dims : {&continuous, &integers}) {
      for (const auto& d : *dims) {
        if (d.parameter.key() == canonical) fail("duplicate variable (" + canonical + ")");
      }
    }
    const DesignParameter p = find_design_parameter(canonical, study.flight, study.file.string() + ": " + path);
    if (!node.is_table()) vs.fail(key, "expected { min = ..., max = ... } or, for an integer key, { values = [...] }");
    const TomlSection t = vs.section(key);
    if (p.integer()) {
      if (t.has("min") || t.has("max")) fail("an integer key is enumerated: give values = [...], not min/max");
      const toml::array* arr = node.as_table()->get("values") ? node.as_table()->get("values")->as_array() : nullptr;
      if (!arr || arr->empty()) t.fail("values", "expected a non-empty array of integers");
      IntegerChoices choices;
      for (const auto& e : *arr) {
        const double v = e.value<double>().value_or(std::nan(""));
        if (!p.admits(v)) t.fail("values", "element " + number_text(v) + " must be " + p.constraint());
        choices.values.push_back(v);
      }
      t.ignore("values");
      t.finish();
      integers.push_back({p, std::move(choices)});
      continue;
    }
    if (t.has("values")) fail("values = [...] is for integer keys; give { min = ..., max = ... } for " + canonical);
    const Interval bounds{t.number("min"), t.number("max")};
    t.finish();
    const double now = p.value_in(study.flight);
    if (p.admits(bounds.min) && p.admits(bounds.max) && bounds.min < bounds.max && !(now >= bounds.min && now <= bounds.max)) {
      fail("the study's value " + number_text(now) + " " + std::string(p.units()) + " lies outside [min, max] = [" +
           number_text(bounds.min) + ", " + number_text(bounds.max) + "]: the study's design is the first seed");
    }
    continuous.push_back({p, bounds});
  }
  vs.finish();
  if (continuous.empty()) {
    throw ConfigError(study.file.string() + ": optimize.variables: needs at least one continuous variable");
  }
  spec.design.variables = DesignSpace(std::move(continuous));
  spec.integers = DesignSpace(std::move(integers));
  // Every point inside the bounds must be a flyable program (a solver goes anywhere in them).
  for (const auto& overlap : {spec.design.variables.pitch_overlap(study.flight),
                              spec.design.variables.throttle_overlap(study.flight)}) {
    if (overlap) throw ConfigError(study.file.string() + ": optimize.variables: " + *overlap);
  }
  // Under closed-loop guidance the pitch program ends where guidance engages (the study's own
  // flight says when): a variable of a later event would change nothing.
  if (study.flight.guidance.closed_loop()) {
    const double engagement_s = fly(study.flight).guidance_start_s;
    if (std::isfinite(engagement_s)) {
      if (auto unflown = spec.design.variables.unflown_under_guidance(study.flight, engagement_s)) {
        throw ConfigError(study.file.string() + ": optimize.variables." + *unflown);
      }
    }
  }
}

void read_constraints(const TomlSection& cs, const toml::table& table, OptimizeSpec& spec) {
  for (const auto& [key_node, node] : table) {
    const std::string key(key_node.str());
    if (!is_result_column(key)) cs.fail(key, "not a result column (see README: the burnout record)");
    if (!node.is_table()) cs.fail(key, "expected { min = ... } and/or { max = ... } in SI units");
    const TomlSection t = cs.section(key);
    ResultBound b;
    b.column = key;
    if (t.has("min")) b.min = t.number("min");
    if (t.has("max")) b.max = t.number("max");
    t.finish();
    if (!t.has("min") && !t.has("max")) cs.fail(key, "give min, max or both");
    if (b.min >= b.max) t.fail("max", "must be > min = " + number_text(b.min));
    spec.design.constraints.push_back(b);
  }
  cs.finish();
}

}  // namespace

std::optional<FieldViolation> OptimizeSpec::violation() const {
  if (auto v = design.violation()) return v;
  if (auto v = solver.violation()) return v;
  if (auto v = global.violation()) return v;
  if (auto v = range_violation("seeds", double(seeds), kSeeds)) return v;
  if (!seed_sweep) return std::nullopt;
  for (const DesignDimension& axis : seed_sweep->space.dimensions()) {
    const std::string field = "seed_sweep." + quoted_key(axis.parameter.key());
    const auto k = design.variables.index_of(axis.parameter.key());
    if (!k) return FieldViolation{field, NAN, "a continuous variable of optimize.variables (seed sweeps set variables)"};
    const Interval& bounds = std::get<Interval>(design.variables.dimensions()[*k].domain);
    for (double v : std::get<GridValues>(axis.domain).values) {
      if (v < bounds.min || v > bounds.max) {
        return FieldViolation{field, v, "inside the variable's [min, max] = [" + number_text(bounds.min) + ", " +
                                            number_text(bounds.max) + "]"};
      }
    }
  }
  return std::nullopt;
}

OptimizeSpec read_optimize_spec(const Study& study) {
  const toml::table* opt = study.resolved["optimize"].as_table();
  if (!opt) throw ConfigError(study.file.string() + ": optimize: missing (theo optimize needs an [optimize] table)");
  const TomlSection s(*opt, study.file, "optimize");
  OptimizeSpec spec;
  const TomlSection vs = s.section("variables");
  read_variables(study, vs, *(*opt)["variables"].as_table(), spec);
  spec.design.objective = read_objective(s, spec);
  spec.design.target_fraction = s.number("target_fraction", spec.design.target_fraction);
  spec.solver.algorithm = s.string("algorithm", spec.solver.algorithm);
  spec.solver.max_evaluations =
      static_cast<std::size_t>(s.integer_at_least("max_evaluations", long(spec.solver.max_evaluations), 1));
  spec.seeds = static_cast<std::size_t>(s.integer_at_least("seeds", long(spec.seeds), 1));
  GlobalSearchOptions& g = spec.global;
  g.algorithm = s.string("global", g.algorithm);
  g.max_evaluations = static_cast<std::size_t>(s.integer_at_least("global_evaluations", long(g.max_evaluations), 1));
  g.islands = static_cast<std::size_t>(s.integer_at_least("islands", long(g.islands), 1));
  g.penalty = s.number("penalty", g.penalty);
  g.seed = static_cast<std::uint64_t>(s.integer_at_least("seed", long(g.seed), 0));
  spec.design.inequality_tolerance = spec.solver.inequality_tolerance;
  if (const auto cs = s.optional_section("constraints")) read_constraints(*cs, *(*opt)["constraints"].as_table(), spec);
  if (const auto ss = s.optional_section("seed_sweep")) {
    spec.seed_sweep = read_sweep_axes(study, *(*opt)["seed_sweep"].as_table(), *ss);
  }
  s.finish();
  s.fail_on(spec.violation());
  return spec;
}

}  // namespace theo
