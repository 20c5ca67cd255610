#pragma once
/// Flights that differ only in their pitch programs rise vertically alike until the first of their
/// pitch events begins (the thesis's sweeps vary pitch start, length and rate per vehicle). A
/// SharedRise flies that vertical rise once, keeping the flight's whole state after each step, and
/// flies each pitch program on from the last kept state whose steps its first event would not have
/// changed; the first flight with a given first-event instant keeps its state there, before the
/// event, and later flights with that instant fly on from it. The result is fly()'s, bit for bit:
/// the integrator takes the same steps whether or not the flight pauses after them, and before the
/// first pitch event nothing a flight does depends on its pitch program.
#include <memory>

#include "engine/flight/flight_config.hpp"
#include "engine/flight/flight_result.hpp"

namespace theo {

class SharedRise {
 public:
  /// `config`: any of the flights that share the rise (its pitch program is not used). Copied.
  explicit SharedRise(const FlightConfig& config);
  ~SharedRise();
  SharedRise(const SharedRise&) = delete;
  SharedRise& operator=(const SharedRise&) = delete;

  /// fly(config), bit for bit, for a `config` equal to the constructor's in everything but the
  /// pitch program (the caller's promise; a sweep knows it from its axes). Flies the shared rise
  /// on as far as this flight's first pitch event needs. Not thread-safe: one per task. Throws
  /// ConfigError for a configuration that breaks a rule of its types, as fly() does.
  FlightResult fly(const FlightConfig& config);

  /// Flights flown on from a kept state of the rise so far, not alone (for tests).
  std::size_t resumed_flights() const;

 private:
  struct Rise;
  std::unique_ptr<Rise> rise_;
};

}  // namespace theo
