#include "io/study/optimize_spec.hpp"

#include <cmath>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"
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
  bool is_variable = false;
  for (const DesignVariable& v : spec.design.variables) is_variable = is_variable || v.parameter.key == obj.quantity;
  if (!is_variable && !is_result_column(obj.quantity)) {
    s.fail("objective", "\"" + obj.quantity +
                            "\" is neither a result column (e.g. glow_kg) nor a key of optimize.variables");
  }
  return obj;
}

void read_variables(const Study& study, const TomlSection& vs, const toml::table& table, OptimizeSpec& spec) {
  for (const auto& [key_node, node] : table) {
    const std::string key(key_node.str());
    const std::string path = vs.key_path(key);
    const std::string canonical = canonical_design_key(key);
    const auto fail = [&](const std::string& why) { throw ConfigError(study.file.string() + ": " + path + ": " + why); };
    for (const auto& v : spec.design.variables) {
      if (v.parameter.key == canonical) fail("duplicate variable (" + canonical + ")");
    }
    for (const auto& v : spec.integers) {
      if (v.parameter.key == canonical) fail("duplicate variable (" + canonical + ")");
    }
    DesignParameter p = find_design_parameter(canonical, study.flight, study.file.string() + ": " + path);
    if (!node.is_table()) vs.fail(key, "expected { min = ..., max = ... } or, for an integer key, { values = [...] }");
    const TomlSection t = vs.section(key);
    if (p.integer) {
      if (t.has("min") || t.has("max")) fail("an integer key is enumerated: give values = [...], not min/max");
      const toml::array* arr = node.as_table()->get("values") ? node.as_table()->get("values")->as_array() : nullptr;
      if (!arr || arr->empty()) t.fail("values", "expected a non-empty array of integers");
      IntegerDesignVariable iv{p, {}};
      for (const auto& e : *arr) {
        const double v = e.value<double>().value_or(std::nan(""));
        if (!p.admits(v)) t.fail("values", "element " + number_text(v) + " must be " + p.constraint());
        iv.values.push_back(v);
      }
      t.ignore("values");
      t.finish();
      spec.integers.push_back(std::move(iv));
      continue;
    }
    if (t.has("values")) fail("values = [...] is for integer keys; give { min = ..., max = ... } for " + canonical);
    DesignVariable dv{p, t.number("min"), t.number("max")};
    t.finish();
    if (!p.admits(dv.min)) t.fail("min", "must be " + p.constraint());
    if (!p.admits(dv.max)) t.fail("max", "must be " + p.constraint());
    if (!(dv.min < dv.max)) t.fail("max", "must be > min = " + number_text(dv.min));
    const double now = p.value_in(study.flight);
    if (!(now >= dv.min && now <= dv.max)) {
      fail("the study's value " + number_text(now) + " " + p.units + " lies outside [min, max] = [" +
           number_text(dv.min) + ", " + number_text(dv.max) + "]: the study's design is the first seed");
    }
    spec.design.variables.push_back(std::move(dv));
  }
  vs.finish();
  if (spec.design.variables.empty()) {
    throw ConfigError(study.file.string() + ": optimize.variables: needs at least one continuous variable");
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

std::size_t OptimizeSpec::combination_count() const {
  std::size_t n = 1;
  for (const auto& v : integers) n *= v.values.size();
  return n;
}

std::vector<double> OptimizeSpec::combination(std::size_t k) const {
  std::vector<double> out(integers.size());
  for (std::size_t j = integers.size(); j-- > 0;) {
    out[j] = integers[j].values[k % integers[j].values.size()];
    k /= integers[j].values.size();
  }
  return out;
}

OptimizeSpec read_optimize_spec(const Study& study) {
  const toml::table* opt = study.resolved["optimize"].as_table();
  if (!opt) throw ConfigError(study.file.string() + ": optimize: missing (theo optimize needs an [optimize] table)");
  const TomlSection s(*opt, study.file, "optimize");
  OptimizeSpec spec;
  const TomlSection vs = s.section("variables");
  read_variables(study, vs, *(*opt)["variables"].as_table(), spec);
  spec.design.objective = read_objective(s, spec);
  spec.design.target_fraction =
      s.number_where("target_fraction", spec.design.target_fraction, is_fraction_open, "in (0, 1)");
  spec.solver.algorithm = s.string("algorithm", spec.solver.algorithm);
  spec.solver.max_evaluations =
      static_cast<std::size_t>(s.integer_at_least("max_evaluations", long(spec.solver.max_evaluations), 1));
  spec.seeds = static_cast<std::size_t>(s.integer_at_least("seeds", long(spec.seeds), 1));
  try {
    spec.solver.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(study.file.string() + ": optimize." + e.what());
  }
  if (const auto cs = s.optional_section("constraints")) read_constraints(*cs, *(*opt)["constraints"].as_table(), spec);
  if (const auto ss = s.optional_section("seed_sweep")) {
    spec.seed_sweep = read_sweep_axes(study, *(*opt)["seed_sweep"].as_table(), *ss);
    for (const SweepAxis& a : spec.seed_sweep->grid.axes()) {
      const DesignVariable* var = nullptr;
      for (const auto& v : spec.design.variables) {
        if (v.parameter.key == a.name) var = &v;
      }
      if (!var) ss->fail(a.name, "not a continuous variable of optimize.variables (seed sweeps set variables)");
      for (double v : a.values) {
        if (v < var->min || v > var->max) {
          ss->fail(a.name, "value " + number_text(v) + " lies outside the variable's [min, max] = [" +
                               number_text(var->min) + ", " + number_text(var->max) + "]");
        }
      }
    }
  }
  s.finish();
  return spec;
}

}  // namespace theo
