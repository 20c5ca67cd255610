#pragma once
/// The pitch program (thesis §2.3.2): vertical rise until the primary pitch event, then primary and
/// secondary pitch events, each a constant pitch rate over an interval, with gravity turns (alpha = 0)
/// between them. Times are mission elapsed time since ignition [s].
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/field_violation.hpp"

namespace theo {

struct PitchEvent {
  double start_s = 0.0;     ///< mission time at which the event starts [s]; unused when chained
  double duration_s = 0.0;  ///< length of the event [s]; unused when `until_burnout`
  double rate_rad_s = 0.0;  ///< d(delta)/dt during the event [rad/s]; negative pitches over
  /// The event runs until the vehicle's final burnout, wherever propellant changes put it (the
  /// thesis's 4th secondary event, §2.4.11 Table 2.3, ends at burnout). Only the last event may.
  bool until_burnout = false;
  /// A chained event (a secondary one): it starts this long after the event before it ends [s],
  /// so moving or lengthening an earlier event moves it along (PitchProgram::events resolves it).
  std::optional<double> start_after_s;
  /// End of the event [s]: +infinity for an unresolved `until_burnout` event (see
  /// PitchProgram::events).
  double end_s() const {
    return until_burnout ? std::numeric_limits<double>::infinity() : start_s + duration_s;
  }

  static constexpr ValueRange kStart = ranges::kNonNegative;
  static constexpr ValueRange kStartAfter = ranges::kNonNegative;
  static constexpr ValueRange kDuration = ranges::kPositive;
  static constexpr ValueRange kRate = ranges::kFinite;
  /// The first field outside its range (start_s or start_after_s, duration_s unless until_burnout,
  /// rate_rad_s), or none.
  std::optional<FieldViolation> violation() const;
};

struct PitchProgram {
  PitchEvent primary;
  std::vector<PitchEvent> secondary;  ///< in time order, not overlapping, after the primary
  /// How the body axis returns to the relative velocity when a pitch event ends into the gravity
  /// turn: 0 is the thesis's model, at once (alpha jumps to 0: on configuration A's optimum from
  /// -3 deg); otherwise it pitches at this rate [rad/s] toward the velocity, the attitude
  /// continuous and alpha tracked, until alpha is 0 (a located event), so that a design cannot rest
  /// on an instantaneous turn.
  double realignment_rate_rad_s = 0.0;
  static constexpr ValueRange kRealignmentRate = ranges::kNonNegative;

  /// All events in time order (primary first) with their starts resolved: a chained event starts
  /// its gap after the event before it ends. The ends of `until_burnout` events stay infinite.
  std::vector<PitchEvent> resolved() const;
  /// resolved(), an `until_burnout` event made to end at `final_burnout_s` (duration
  /// max(0, final_burnout_s - start_s)), so every event has a finite end.
  std::vector<PitchEvent> events(double final_burnout_s) const;
  /// Index into `secondary` of the first event that starts before the previous one ends
  /// (events must be in time order and disjoint; an event after an `until_burnout` one always
  /// overlaps it; a chained one never overlaps the event before it), or -1 if there is none.
  int first_overlap() const;
  /// The first rule broken, the field named by its path from here ("secondary[2].start_s"): each
  /// event's ranges, realignment_rate_rad_s; the primary event may not run until burnout; events in time order and
  /// disjoint (the one statement of that rule's message). None when every rule holds.
  std::optional<FieldViolation> violation() const;
  /// The name of event `i` of events(): "pitch.primary", "pitch.secondary[0]", ... (its study key).
  static std::string event_name(std::size_t i);
  /// The order rule's violation by secondary event `i` = `after` starting before `before` (the
  /// event ahead of it) ends: the one statement of that rule's message.
  static FieldViolation overlap_violation(std::size_t i, const PitchEvent& before, const PitchEvent& after);
};

}  // namespace theo
