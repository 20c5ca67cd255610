#include "engine/flight/shared_rise.hpp"

#include <algorithm>
#include <vector>

#include "engine/flight/flight.hpp"
#include "engine/flight/flight_run.hpp"

namespace theo {

/// The rise's own configuration, its flight without a pitch program (paused at its last kept
/// step end) and the states kept, in time order.
struct SharedRise::Rise {
  explicit Rise(const FlightConfig& c) : config(c), run(config, nullptr, false) { run.start(); }
  const FlightConfig config;
  detail::FlightRun run;  ///< refers to `config`
  std::vector<detail::FlightRunState> states;
  /// States at a first pitch event's instant, before its events: every flight whose first event
  /// is then flies alike up to it (at most kMaxPitchStartStates, in the order they were reached).
  std::vector<detail::FlightRunState> at_first_event;
  bool ended = false;  ///< the rise flew to its end
  std::size_t resumed = 0;  ///< flights flown on from a kept state
};

SharedRise::SharedRise(const FlightConfig& config) : rise_(std::make_unique<Rise>(config)) {}
SharedRise::~SharedRise() = default;

std::size_t SharedRise::resumed_flights() const { return rise_->resumed; }

namespace {
/// States kept at first-pitch-event instants per rise (a Table 2.4 vehicle's flights have 11).
constexpr std::size_t kMaxPitchStartStates = 32;
}  // namespace

FlightResult SharedRise::fly(const FlightConfig& config) {
  config.validate();
  // A flight from a state in the air has no pitch program, so no rise to share.
  if (config.initial_state) return theo::fly(config);
  const double first_pitch_s = config.pitch.primary.start_s;  // events are in time order, primary first
  Rise& r = *rise_;
  // The state to fly on from: one kept at this first-event instant, or else the rise's last one
  // whose steps the first event would not have changed, to be kept at the instant on the way.
  const auto kept = std::find_if(r.at_first_event.begin(), r.at_first_event.end(),
                                 [&](const detail::FlightRunState& s) { return s.t_s == first_pitch_s; });
  const bool at_first_event = kept != r.at_first_event.end();
  const detail::FlightRunState* from = at_first_event ? &*kept : nullptr;
  if (!at_first_event) {
    // Keep states until one whose steps the first pitch event would have changed (or the rise's
    // end): then the last one it would not have is known. A flight with its first event at t takes
    // the rise's steps as long as each one's reach (ode::StepperState::step_reach_s, which grows
    // with the steps) stays below t: no step of it would have landed or been stretched on t.
    const auto unaffected = [&](const detail::FlightRunState& s) { return s.stepper.step_reach_s < first_pitch_s; };
    while (!r.ended && (r.states.empty() || unaffected(r.states.back()))) {
      if (r.run.fly_on(true)) {
        r.states.push_back(r.run.state());
      } else {
        r.ended = true;
      }
    }
    const auto after = std::partition_point(r.states.begin(), r.states.end(), unaffected);
    if (after == r.states.begin()) return theo::fly(config);  // no step of the rise before the first event
    from = &*(after - 1);
  }
  detail::FlightRun run(config, r.run.vehicle());
  run.resume(*from);
  ++r.resumed;
  // On to the first event's instant; the state there serves every later flight with that instant.
  if (!at_first_event && run.fly_on(false, first_pitch_s) && run.state().t_s == first_pitch_s &&
      r.at_first_event.size() < kMaxPitchStartStates) {
    r.at_first_event.push_back(run.state());
  }
  run.fly_on();
  return run.finish();
}

}  // namespace theo
