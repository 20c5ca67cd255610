#include "engine/design/design_space.hpp"

#include <algorithm>

#include "engine/core/number_text.hpp"

namespace theo {

DesignSpace::DesignSpace(std::vector<DesignDimension> dimensions) : dims_(std::move(dimensions)) {
  std::vector<SweepAxis> axes;
  for (const DesignDimension& d : dims_) {
    if (const auto* g = std::get_if<GridValues>(&d.domain)) {
      axes.push_back({d.parameter.key(), std::string(d.parameter.units()), g->values});
    }
  }
  grid_ = SweepGrid(std::move(axes));
}

std::optional<std::size_t> DesignSpace::index_of(std::string_view key) const {
  for (std::size_t k = 0; k < dims_.size(); ++k) {
    if (dims_[k].parameter.key() == key) return k;
  }
  return std::nullopt;
}

void DesignSpace::configure(FlightConfig& config, std::span<const double> point) const {
  for (std::size_t k = 0; k < dims_.size(); ++k) dims_[k].parameter.apply(config, point[k]);
}

DesignPoint DesignSpace::point_in(const FlightConfig& config) const {
  DesignPoint p;
  p.reserve(dims_.size());
  for (const DesignDimension& d : dims_) p.push_back(d.parameter.value_in(config));
  return p;
}

FlightConfig DesignSpace::case_config(const FlightConfig& base, std::uint64_t case_index) const {
  FlightConfig c = base;
  configure(c, grid_point(case_index));
  return c;
}

std::size_t DesignSpace::combination_count() const {
  std::size_t n = 1;
  for (const DesignDimension& d : dims_) {
    if (const auto* c = std::get_if<IntegerChoices>(&d.domain)) n *= c->values.size();
  }
  return n;
}

std::vector<double> DesignSpace::combination(std::size_t k) const {
  std::vector<const IntegerChoices*> choices;
  for (const DesignDimension& d : dims_) {
    if (const auto* c = std::get_if<IntegerChoices>(&d.domain)) choices.push_back(c);
  }
  std::vector<double> out(choices.size());
  for (std::size_t j = choices.size(); j-- > 0;) {
    out[j] = choices[j]->values[k % choices[j]->values.size()];
    k /= choices[j]->values.size();
  }
  return out;
}

namespace {

/// The smallest or largest value dimension `d` can take (a sweep axis's values, an interval's ends).
double extreme(const DesignDimension& d, bool largest) {
  if (const auto* g = std::get_if<GridValues>(&d.domain)) {
    return largest ? *std::max_element(g->values.begin(), g->values.end())
                   : *std::min_element(g->values.begin(), g->values.end());
  }
  if (const auto* i = std::get_if<Interval>(&d.domain)) return largest ? i->max : i->min;
  const auto& c = std::get<IntegerChoices>(d.domain).values;
  return largest ? *std::max_element(c.begin(), c.end()) : *std::min_element(c.begin(), c.end());
}

}  // namespace

std::optional<std::string> DesignSpace::pitch_overlap(const FlightConfig& base) const {
  if (base.initial_state) return std::nullopt;
  const PitchProgram& p = base.pitch;
  const auto event = [&](std::size_t e) -> const PitchEvent& { return e == 0 ? p.primary : p.secondary[e - 1]; };
  for (std::size_t i = 0; i < p.secondary.size(); ++i) {
    PitchEvent before = event(i), after = event(i + 1);
    if (before.until_burnout) continue;  // only the last event may; the base's own rule says so
    std::string values;
    // The worst case of the pair: the latest start and longest duration ahead, the earliest start after.
    const auto worst = [&](std::size_t e, const char* field, bool largest, double& value) {
      const std::string key = PitchProgram::event_name(e) + "." + field;
      if (const auto k = index_of(key)) {
        value = extreme(dims_[*k], largest);
        values += " " + key + " = " + number_text(value);
      }
    };
    worst(i, "start_s", true, before.start_s);
    worst(i, "duration_s", true, before.duration_s);
    worst(i + 1, "start_s", false, after.start_s);
    if (after.start_s < before.end_s()) {
      const FieldViolation v = PitchProgram::overlap_violation(i, before, after);
      return "pitch events overlap for" + values + ": pitch." + v.field + " = " + number_text(v.value) +
             " must be " + v.constraint;
    }
  }
  return std::nullopt;
}

}  // namespace theo
