#include "engine/models/pitch_program.hpp"

#include <algorithm>
#include <limits>

#include "engine/core/number_text.hpp"

namespace theo {

std::vector<PitchEvent> PitchProgram::resolved() const {
  std::vector<PitchEvent> all{primary};
  all.insert(all.end(), secondary.begin(), secondary.end());
  for (std::size_t i = 1; i < all.size(); ++i) {
    if (all[i].start_after_s) all[i].start_s = all[i - 1].end_s() + *all[i].start_after_s;
  }
  return all;
}

std::vector<PitchEvent> PitchProgram::events(double final_burnout_s) const {
  std::vector<PitchEvent> all = resolved();
  for (PitchEvent& e : all) {
    if (!e.until_burnout) continue;
    e.duration_s = std::max(0.0, final_burnout_s - e.start_s);
    e.until_burnout = false;
  }
  return all;
}

int PitchProgram::first_overlap() const {
  // As resolved() places them, without building the list (every flight checks this).
  double end = primary.end_s();
  bool open_ended = primary.until_burnout;
  for (std::size_t i = 0; i < secondary.size(); ++i) {
    const PitchEvent& e = secondary[i];
    // A chained event starts after the one before it ends, unless that one never ends.
    const double start = e.start_after_s ? end + *e.start_after_s : e.start_s;
    if (e.start_after_s ? open_ended : start < end) return static_cast<int>(i);
    end = e.until_burnout ? std::numeric_limits<double>::infinity() : start + e.duration_s;
    open_ended = e.until_burnout;
  }
  return -1;
}

std::optional<FieldViolation> PitchEvent::violation() const {
  if (start_after_s) {
    if (auto v = range_violation("start_after_s", *start_after_s, kStartAfter)) return v;
  } else if (auto v = range_violation("start_s", start_s, kStart)) {
    return v;
  }
  if (!until_burnout) {
    if (auto v = range_violation("duration_s", duration_s, kDuration)) return v;
  }
  return range_violation("rate_rad_s", rate_rad_s, kRate);
}

std::string PitchProgram::event_name(std::size_t i) {
  return i == 0 ? "pitch.primary" : "pitch.secondary[" + std::to_string(i - 1) + "]";
}

std::optional<FieldViolation> PitchProgram::violation() const {
  if (auto v = prefixed("primary", primary.violation())) return v;
  if (primary.until_burnout) {
    return FieldViolation{"primary.until_burnout", 1.0, "false: only a secondary event may run until burnout"};
  }
  for (std::size_t i = 0; i < secondary.size(); ++i) {
    if (auto v = secondary[i].violation()) return prefixed("secondary[" + std::to_string(i) + "]", std::move(v));
  }
  if (primary.start_after_s) return FieldViolation{"primary.start_after_s", *primary.start_after_s, "unset: only a secondary event follows another"};
  if (auto v = range_violation("realignment_rate_rad_s", realignment_rate_rad_s, kRealignmentRate)) return v;
  const int i = first_overlap();
  if (i < 0) return std::nullopt;
  const std::vector<PitchEvent> all = resolved();
  return overlap_violation(std::size_t(i), all[std::size_t(i)], all[std::size_t(i) + 1]);
}

FieldViolation PitchProgram::overlap_violation(std::size_t i, const PitchEvent& before, const PitchEvent& after) {
  const std::string end = before.until_burnout ? "runs until burnout" : "ends at " + number_text(before.end_s()) + " s";
  const std::string field = "secondary[" + std::to_string(i) + "]." + (after.start_after_s ? "start_after_s" : "start_s");
  return FieldViolation{field, after.start_after_s ? *after.start_after_s : after.start_s,
                        (after.start_after_s ? "unset: a chained event cannot follow " + event_name(i) + ", which "
                                             : ">= the end of " + event_name(i) + " (") +
                            end + (after.start_after_s ? "" : "): events may not overlap")};
}

}  // namespace theo
