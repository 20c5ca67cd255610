#pragma once
/// The one-stage core vehicle the dynamics tests put into a FlightConfig: two engines of 7.5 MN
/// vacuum thrust, Isp 300 s, 2 m^2 exit area each, 800 t of propellant, 100 t inert, an 8 m core.
/// Round numbers, not a real vehicle: the tests check identities of the dynamics, not a design.
#include "engine/flight/flight_config.hpp"

namespace theo::test {

inline void set_core_vehicle(FlightConfig& cfg) {
  CoreStage s1;
  s1.engines.engine = {"test", 7.5e6, 300.0, 2.0};
  s1.engines.engine_count = 2;
  s1.propellant_mass_kg = 8e5;
  s1.inert_mass_kg = 1e5;
  cfg.vehicle.stage1 = s1;
  cfg.vehicle.core_diameter_m = 8.0;
}

}  // namespace theo::test
