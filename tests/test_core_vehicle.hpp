#pragma once
/// The one-stage core vehicle the dynamics tests put into a FlightConfig: two engines of 7.5 MN
/// vacuum thrust, Isp 300 s, 2 m^2 exit area each, 800 t of propellant, 100 t inert, an 8 m core.
/// Round numbers, not a real vehicle: the tests check identities of the dynamics, not a design.
#include "engine/core/units.hpp"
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

/// An upper stage for two-stage tests: one engine of 1 MN vacuum thrust, Isp 450 s, 1 m^2 exit
/// area; 100 t of propellant, 10 t inert (round numbers, as the core vehicle's).
inline CoreStage upper_stage() {
  CoreStage s2;
  s2.engines.engine = {"upper", 1.0e6, 450.0, 1.0};
  s2.engines.engine_count = 1;
  s2.propellant_mass_kg = 1e5;
  s2.inert_mass_kg = 1e4;
  return s2;
}
/// Its mass flow T / (Isp g0) [kg/s].
inline constexpr double kUpperStageFlow_kg_s = 1.0e6 / (450.0 * units::kStandardGravity_m_s2);

/// The dynamics tests' configuration: WGS-84 with J2, US76, the core vehicle, a drag and a CL_alpha
/// table with knots inside the Mach range flown (round numbers), launch azimuth 70 deg.
inline FlightConfig core_vehicle_config() {
  FlightConfig cfg;
  cfg.aerodynamics = Aerodynamics(Table1D({0.0, 1.0, 3.0, 10.0}, {0.3, 0.7, 0.4, 0.25}, "cd"),
                                  Table1D({0.0, 1.0, 5.0, 10.0}, {0.05, 0.06, 0.075, 0.07}, "cl_alpha"));
  set_core_vehicle(cfg);
  cfg.site.azimuth_rad = 70.0 * units::kRadPerDeg;
  return cfg;
}

}  // namespace theo::test
