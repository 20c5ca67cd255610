#include "engine/flight/shared_rise.hpp"

#include <algorithm>
#include <vector>

#include "engine/flight/flight.hpp"
#include "engine/flight/flight_run.hpp"

namespace theo {

/// The rise's own configuration, its flight without a pitch program (paused at its last kept
/// breakpoint) and the states kept, in time order.
struct SharedRise::Rise {
  explicit Rise(const FlightConfig& c) : config(c), run(config, nullptr, false) { run.start(); }
  const FlightConfig config;
  detail::FlightRun run;  ///< refers to `config`
  std::vector<detail::FlightRunState> states;
  bool ended = false;  ///< the rise flew to its end (no breakpoint left before it)
};

SharedRise::SharedRise(const FlightConfig& config) : rise_(std::make_unique<Rise>(config)) {}
SharedRise::~SharedRise() = default;

std::size_t SharedRise::kept_states() const { return rise_->states.size(); }

FlightResult SharedRise::fly(const FlightConfig& config) {
  // A flight from a state in the air has no pitch program, so no rise to share.
  if (config.initial_state) return theo::fly(config);
  const double first_pitch_s = config.pitch.primary.start_s;  // events are in time order, primary first
  Rise& r = *rise_;
  // Keep states until one at or after the first pitch event (or the rise's end): then the last
  // one before it is known.
  while (!r.ended && (r.states.empty() || r.states.back().t_s < first_pitch_s)) {
    if (r.run.fly_on(true)) {
      r.states.push_back(r.run.state());
    } else {
      r.ended = true;
    }
  }
  const auto after = std::lower_bound(r.states.begin(), r.states.end(), first_pitch_s,
                                      [](const detail::FlightRunState& s, double t) { return s.t_s < t; });
  if (after == r.states.begin()) return theo::fly(config);  // no breakpoint before the first event
  detail::FlightRun run(config, r.run.vehicle());
  run.resume(*(after - 1));
  run.fly_on();
  return run.finish();
}

}  // namespace theo
