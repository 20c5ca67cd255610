#pragma once
/// The pitch program (thesis §2.3.2): vertical rise until the primary pitch event, then primary and
/// secondary pitch events, each a constant pitch rate over an interval, with gravity turns (alpha = 0)
/// between them. Times are mission elapsed time since ignition [s].
#include <vector>

namespace theo {

struct PitchEvent {
  double start_s = 0.0;     ///< mission time at which the event starts [s]
  double duration_s = 0.0;  ///< length of the event [s]
  double rate_rad_s = 0.0;  ///< d(delta)/dt during the event [rad/s]; negative pitches over
  double end_s() const { return start_s + duration_s; }
};

struct PitchProgram {
  PitchEvent primary;
  std::vector<PitchEvent> secondary;  ///< in time order, not overlapping, after the primary

  /// All events in time order (primary first).
  std::vector<PitchEvent> events() const;
  /// Index into `secondary` of the first event that starts before the previous one ends
  /// (events must be in time order and disjoint), or -1 if there is none.
  int first_overlap() const;
};

}  // namespace theo
