#include "io/study/sweep_spec.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <regex>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"
#include "engine/design/design_parameters.hpp"
#include "io/study/toml_section.hpp"

namespace theo {

namespace {

/// Up to this many combinations of the pitch axes are checked for overlapping events up front;
/// beyond it the check would take longer than it saves (flights report any overlap as they fly).
constexpr std::uint64_t kMaxPitchCombinationsChecked = 5000000;

/// Pitch events must stay ordered and disjoint for every combination of the pitch axes.
void check_pitch_combinations(const FlightConfig& base, const std::vector<SweepAxis>& axes,
                              const std::vector<DesignParameter>& params, const std::filesystem::path& file) {
  std::vector<std::size_t> pitch_axes;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    if (is_pitch_program_key(axes[k].name)) pitch_axes.push_back(k);
  }
  std::uint64_t combos = 1;
  for (std::size_t k : pitch_axes) {
    // Checked before multiplying: the product of the axis sizes may exceed 64 bits (the grid
    // itself then refuses it), and a wrapped product would check an arbitrary subset.
    const std::uint64_t n = axes[k].values.size();
    if (combos > kMaxPitchCombinationsChecked / n) return;
    combos *= n;
  }
  if (combos > kMaxPitchCombinationsChecked) return;
  FlightConfig cfg = base;
  for (std::uint64_t c = 0; c < combos; ++c) {
    std::uint64_t rest = c;
    std::string where;
    for (std::size_t j = pitch_axes.size(); j-- > 0;) {
      const SweepAxis& a = axes[pitch_axes[j]];
      const double v = a.values[rest % a.values.size()];
      rest /= a.values.size();
      params[pitch_axes[j]].apply(cfg, v);
      where += " " + a.name + " = " + number_text(v);
    }
    if (const int i = cfg.pitch.first_overlap(); i >= 0) {
      const double end = i == 0 ? cfg.pitch.primary.end_s() : cfg.pitch.secondary[i - 1].end_s();
      throw ConfigError(file.string() + ": sweep.axes: pitch events overlap for" + where +
                        ": a secondary event starts at " + number_text(cfg.pitch.secondary[i].start_s) +
                        " s before the previous one ends at " + number_text(end) + " s");
    }
  }
}

}  // namespace

SweepSpec read_sweep_axes(const Study& study, const toml::table& axes_table, const TomlSection& axes_s) {
  SweepSpec spec;
  std::vector<SweepAxis> axes;
  std::vector<DesignParameter> params;
  // Axes in the order the file states them (toml::table is sorted by key; keys keep their source
  // position). Keys added by --set have no position and come last, in key order.
  std::vector<std::pair<const toml::key*, const toml::node*>> ordered;
  for (const auto& [key_node, node] : axes_table) ordered.emplace_back(&key_node, &node);
  std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
    const auto pa = a.first->source().begin, pb = b.first->source().begin;
    const bool ha = pa.line > 0, hb = pb.line > 0;
    if (ha != hb) return ha;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  for (const auto& [key_ptr, node_ptr] : ordered) {
    const toml::node& node = *node_ptr;
    const std::string key(key_ptr->str());
    const std::string path = axes_s.key_path(key);
    const auto fail = [&](const std::string& why) {
      throw ConfigError(study.file.string() + ": " + path + ": " + why);
    };
    const std::string canonical = canonical_design_key(key);
    for (const auto& a : axes) {
      if (a.name == canonical) fail("duplicate axis (" + canonical + " is already swept)");
    }
    DesignParameter p = find_design_parameter(canonical, study.flight, study.file.string() + ": " + path);
    SweepAxis axis;
    axis.name = canonical;  // files and tools name axes by their study key path
    axis.units = p.units;
    if (node.is_number()) {
      axis.values = {axes_s.number(key)};
    } else if (node.is_table()) {
      const TomlSection a = axes_s.section(key);
      if (a.has("values")) {
        const toml::array* arr = node.as_table()->get("values")->as_array();
        if (!arr || arr->empty()) a.fail("values", "expected a non-empty array of numbers");
        for (const auto& v : *arr) {
          if (!v.is_number() || !std::isfinite(v.value<double>().value())) {
            a.fail("values", "every element must be a finite number");
          }
          axis.values.push_back(v.value<double>().value());
        }
        a.ignore("values");
      } else {
        axis.values = range_values(a.number("min"), a.number("max"), a.number("step"),
                                   study.file.string() + ": " + path);
      }
      a.finish();
    } else {
      axes_s.fail(key, "expected a number, {min, max, step} or {values = [...]}");
    }
    axes_s.ignore(key);
    for (double v : axis.values) {
      const std::string text = number_text(v);
      if (!p.admits(v)) fail("value " + text + " must be " + p.constraint());
    }
    axes.push_back(std::move(axis));
    params.push_back(std::move(p));
  }
  if (axes.empty()) axes_s.fail("", "no axes: give at least one swept parameter");
  check_pitch_combinations(study.flight, axes, params, study.file);
  try {
    spec.grid = SweepGrid(std::move(axes));
  } catch (const ConfigError& e) {
    throw ConfigError(study.file.string() + ": sweep.axes: " + e.what());
  }
  spec.configure = [params](FlightConfig& cfg, const std::vector<double>& values) {
    for (std::size_t k = 0; k < values.size(); ++k) params[k].apply(cfg, values[k]);
  };
  return spec;
}

SweepSpec read_sweep_spec(const Study& study) {
  const toml::table* sweep = study.resolved["sweep"].as_table();
  if (!sweep) throw ConfigError(study.file.string() + ": sweep: missing (a sweep needs a [sweep] table)");
  const TomlSection s(*sweep, study.file, "sweep");
  const auto case_limit =
      static_cast<std::uint64_t>(s.integer_at_least("case_limit", long(SweepSpec{}.case_limit), 1));
  const TomlSection axes_s = s.section("axes");
  s.finish();
  SweepSpec spec = read_sweep_axes(study, *(*sweep)["axes"].as_table(), axes_s);
  spec.case_limit = case_limit;
  return spec;
}

}  // namespace theo
