#include "engine/models/pitch_program.hpp"

#include <algorithm>

#include "engine/core/number_text.hpp"

namespace theo {

std::vector<PitchEvent> PitchProgram::events(double final_burnout_s) const {
  std::vector<PitchEvent> all{primary};
  all.insert(all.end(), secondary.begin(), secondary.end());
  for (PitchEvent& e : all) {
    if (!e.until_burnout) continue;
    e.duration_s = std::max(0.0, final_burnout_s - e.start_s);
    e.until_burnout = false;
  }
  return all;
}

int PitchProgram::first_overlap() const {
  double end = primary.end_s();
  for (std::size_t i = 0; i < secondary.size(); ++i) {
    if (secondary[i].start_s < end) return static_cast<int>(i);
    end = secondary[i].end_s();
  }
  return -1;
}

std::optional<FieldViolation> PitchEvent::violation() const {
  if (auto v = range_violation("start_s", start_s, kStart)) return v;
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
  const int i = first_overlap();
  if (i < 0) return std::nullopt;
  return overlap_violation(std::size_t(i), i == 0 ? primary : secondary[std::size_t(i) - 1], secondary[std::size_t(i)]);
}

FieldViolation PitchProgram::overlap_violation(std::size_t i, const PitchEvent& before, const PitchEvent& after) {
  const std::string end = before.until_burnout ? "runs until burnout" : "ends at " + number_text(before.end_s()) + " s";
  return FieldViolation{"secondary[" + std::to_string(i) + "].start_s", after.start_s,
                        ">= the end of " + event_name(i) + " (" + end + "): events may not overlap"};
}

}  // namespace theo
