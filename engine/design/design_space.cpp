#include "engine/design/design_space.hpp"

#include <algorithm>

#include <stdexcept>

#include "engine/core/number_text.hpp"
#include "engine/design/sample_stream.hpp"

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

DesignSpace::DesignSpace(std::vector<DesignDimension> dimensions, SamplePlan plan)
    : dims_(std::move(dimensions)), plan_(plan) {
  for (const DesignDimension& d : dims_) {
    if (!std::holds_alternative<Dispersion>(d.domain)) {
      throw std::logic_error("DesignSpace: " + d.parameter.key() + " is not a dispersion in a Monte Carlo space");
    }
    streams_.push_back(sample_stream_id(d.parameter.key()));
  }
}

DesignPoint DesignSpace::case_point(std::uint64_t case_index) const {
  if (!plan_) return grid_.values(case_index);
  DesignPoint p(dims_.size());
  for (std::size_t k = 0; k < dims_.size(); ++k) {
    p[k] = std::get<Dispersion>(dims_[k].domain).value(sample_uniform(plan_->seed, case_index, streams_[k]));
  }
  return p;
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
  configure(c, case_point(case_index));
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
  if (const auto* s = std::get_if<Dispersion>(&d.domain)) return largest ? s->highest_value() : s->lowest_value();
  const auto& c = std::get<IntegerChoices>(d.domain).values;
  return largest ? *std::max_element(c.begin(), c.end()) : *std::min_element(c.begin(), c.end());
}

}  // namespace

std::optional<std::string> DesignSpace::pitch_overlap(const FlightConfig& base) const {
  if (base.initial_state) return std::nullopt;
  const std::vector<PitchEvent> events = base.pitch.resolved();
  // The latest each event can end, event by event down the program, and the values that make it
  // so: a fixed start, or the latest start; a chained one from the latest end before it and its
  // longest gap; then its longest duration. Each dimension enters once, so the worst case is a
  // point of the space.
  std::string chain;  // "KEY = V ..." of the dimensions the latest end so far rests on
  const auto worst = [&](std::size_t e, const char* field, bool largest, double fallback, std::string& text) {
    const std::string key = PitchProgram::event_name(e) + "." + field;
    const auto k = index_of(key);
    if (!k) return fallback;
    const double v = extreme(dims_[*k], largest);
    text += " " + key + " = " + number_text(v);
    return v;
  };
  PitchEvent before = events[0];
  before.start_s = worst(0, "start_s", true, events[0].start_s, chain);
  before.duration_s = worst(0, "duration_s", true, events[0].duration_s, chain);
  for (std::size_t e = 1; e < events.size(); ++e) {
    PitchEvent after = events[e];
    std::string values = chain;
    if (after.start_after_s) {
      if (before.until_burnout) {
        return "pitch events overlap: pitch." + PitchProgram::overlap_violation(e - 1, before, after).field +
               " must be " + PitchProgram::overlap_violation(e - 1, before, after).constraint;
      }
      after.start_after_s = worst(e, "start_after_s", true, *after.start_after_s, chain);
      after.start_s = before.end_s() + *after.start_after_s;
    } else {
      after.start_s = worst(e, "start_s", false, after.start_s, values);
      if (after.start_s < before.end_s()) {
        const FieldViolation v = PitchProgram::overlap_violation(e - 1, before, after);
        return "pitch events overlap for" + values + ": pitch." + v.field + " = " + number_text(v.value) +
               " must be " + v.constraint;
      }
      chain.clear();
      after.start_s = worst(e, "start_s", true, events[e].start_s, chain);
    }
    if (!after.until_burnout) after.duration_s = worst(e, "duration_s", true, after.duration_s, chain);
    before = after;
  }
  return std::nullopt;
}

std::optional<std::string> DesignSpace::unflown_under_guidance(const FlightConfig& base, double engagement_s) const {
  if (base.initial_state) return std::nullopt;
  const std::vector<PitchEvent> events = base.pitch.resolved();
  const auto least = [&](std::size_t e, const char* field, double fallback) {
    const auto k = index_of(PitchProgram::event_name(e) + "." + field);
    return k ? extreme(dims_[*k], false) : fallback;
  };
  double end_before_s = 0.0;  // the earliest end of the event before
  for (std::size_t e = 0; e < events.size(); ++e) {
    const PitchEvent& ev = events[e];
    const double start_s = ev.start_after_s ? end_before_s + least(e, "start_after_s", *ev.start_after_s)
                                            : least(e, "start_s", ev.start_s);
    const std::string prefix = PitchProgram::event_name(e) + ".";
    if (start_s >= engagement_s) {
      for (const DesignDimension& d : dims_) {
        if (d.parameter.key().starts_with(prefix)) {
          return quoted_key(d.parameter.key()) + ": its event starts at " + number_text(start_s) +
                 " s at the earliest, when [guidance] has taken over (it engages at " + number_text(engagement_s) +
                 " s in the study's own flight): the event is not flown, remove the variable";
        }
      }
    }
    end_before_s = start_s + (ev.until_burnout ? 0.0 : least(e, "duration_s", ev.duration_s));
  }
  return std::nullopt;
}

std::optional<std::string> DesignSpace::throttle_overlap(const FlightConfig& base) const {
  for (int n = 1; n <= 2; ++n) {
    const std::optional<CoreStage>& stage = n == 1 ? base.vehicle.stage1 : base.vehicle.stage2;
    if (!stage) continue;
    const std::vector<ThrottleEvent>& events = stage->throttle_events;
    std::string values;  // the extremes `worst` took, named
    // `field` of event e at its space's extreme (the largest or smallest), or `fallback` where fixed.
    const auto worst = [&](std::size_t e, const char* field, bool largest, double fallback) {
      const std::string key = "vehicle.stage" + std::to_string(n) + ".throttle_events[" + std::to_string(e) + "]." + field;
      const auto d = index_of(key);
      if (!d) return fallback;
      const double v = extreme(dims_[*d], largest);
      values += " " + key + " = " + number_text(v);
      return v;
    };
    if (stage->state_throttled()) {
      // Armed one after another in flight: no times to overlap, but a Mach window must end above
      // its start everywhere (its latest start against its earliest end).
      for (std::size_t k = 0; k < events.size(); ++k) {
        if (events[k].trigger != ThrottleTrigger::Mach) continue;
        values.clear();
        const double start = worst(k, "start_mach", true, events[k].start_mach);
        const double end = worst(k, "end_mach", false, events[k].end_mach);
        if (!(end > start)) {
          return "a Mach window ends at or below its start for" + values + ": vehicle.stage" + std::to_string(n) +
                 ".throttle_events[" + std::to_string(k) + "].end_mach = " + number_text(end) +
                 " must be > its start_mach (" + number_text(start) + ")";
        }
      }
      continue;
    }
    // Each pair's worst case: the latest end of the one before (its latest start, longest
    // duration) against the earliest start of the next; separate dimensions, so a point of the space.
    for (std::size_t k = 1; k < events.size(); ++k) {
      values.clear();
      const double end_before_s = worst(k - 1, "start_s", true, events[k - 1].start_s) +
                                  worst(k - 1, "duration_s", true, events[k - 1].duration_s);
      const double start_s = worst(k, "start_s", false, events[k].start_s);
      if (start_s < end_before_s) {
        return "throttle events overlap for" + values + ": vehicle.stage" + std::to_string(n) + ".throttle_events[" +
               std::to_string(k) + "].start_s = " + number_text(start_s) + " must be >= the end of throttle_events[" +
               std::to_string(k - 1) + "] (" + number_text(end_before_s) + " s)";
      }
    }
  }
  return std::nullopt;
}

}  // namespace theo
