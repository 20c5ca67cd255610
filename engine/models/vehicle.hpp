#pragma once
/// The launch vehicle: optional strap-on boosters and up to two liquid core stages, payload and
/// shroud. Covers the thesis's Table 7.1 classes: 2.5-stage (boosters + stage 1 + stage 2),
/// 2-stage (stage 1 + stage 2), 1.5-stage (boosters + stage 1), and booster-as-first-stage
/// (boosters + stage 2, no stage 1). Immutable configuration.
#include <optional>
#include <vector>

#include "engine/models/propulsion.hpp"

namespace theo {

/// A while during which a liquid stage runs at another throttle (a throttle bucket through max q,
/// as the Shuttle and SLS fly): from `start_s` (mission time) for `duration_s` the engines run at
/// `level` instead of the stage's throttle, then return to it. Thrust and mass flow follow the
/// level as they follow the throttle (the back-pressure loss stays, thesis Eq. 4.6; Isp is the
/// engine's), so the stage burns as long as its propellant lasts.
struct ThrottleEvent {
  double start_s = 0.0;     ///< mission time the level starts [s]
  double duration_s = 0.0;  ///< how long it holds [s]
  double level = 1.0;       ///< fraction of rated vacuum thrust [-]
  double end_s() const { return start_s + duration_s; }

  static constexpr ValueRange kStart = ranges::kNonNegative;
  static constexpr ValueRange kDuration = ranges::kPositive;
  static constexpr ValueRange kLevel = LiquidCluster::kThrottle;
  /// The first field outside its range (start_s, duration_s, level), or none.
  std::optional<FieldViolation> violation() const;
};

/// A liquid core stage.
struct CoreStage {
  LiquidCluster engines;
  double propellant_mass_kg = 0.0;  ///< usable propellant [kg]
  double inert_mass_kg = 0.0;       ///< structure + engines, dropped at separation [kg]
  /// If set, inert mass follows the propellant: m_i = eps m_p / (1 - eps) (thesis §7.2.2).
  std::optional<double> inert_fraction;
  /// Throttle changes, in time order and disjoint; none: the stage burns at its throttle throughout.
  std::vector<ThrottleEvent> throttle_events;

  static constexpr ValueRange kPropellantMass = ranges::kPositive;
  static constexpr ValueRange kInertMass = ranges::kNonNegative;
  static constexpr ValueRange kInertFraction = ranges::kFractionOpen;
  /// The first field outside its range: the engines' (engine_count, throttle, the engine's
  /// vacuum_thrust_n, ...), propellant_mass_kg, inert_fraction, inert_mass_kg, each throttle event's
  /// ("throttle_events[1].level"), the events in time order and disjoint; or none.
  std::optional<FieldViolation> violation() const;
  /// The engines at throttle `level` (a throttle event's).
  LiquidCluster engines_at(double level) const {
    LiquidCluster c = engines;
    c.throttle = level;
    return c;
  }

  /// Sets the propellant and, if the inert mass is given as a fraction, the inert mass with it.
  void set_propellant_mass(double propellant_kg);

  /// How long the stage burns when it ignites at mission time `ignition_s` [s]: until its
  /// propellant is spent at the throttle, and at each event's level while that event holds.
  double burn_time_s(double ignition_s = 0.0) const;
};

/// Inert mass from an inert-mass fraction eps = m_i / (m_i + m_p) (thesis Eq. 7.1):
/// m_i = eps * m_p / (1 - eps). The thesis's Eq. 7.2 is misprinted as eps*m_p/(1 - m_p).
double inert_mass_from_fraction_kg(double inert_fraction, double propellant_mass_kg);

struct Vehicle {
  std::optional<BoosterSet> boosters;
  std::optional<CoreStage> stage1;  ///< fires from ignition (t = 0) with the boosters
  std::optional<CoreStage> stage2;  ///< ignites when stage 1 (or, without one, the boosters) is spent
  double payload_mass_kg = 0.0;
  double shroud_mass_kg = 0.0;      ///< jettisoned when aerodynamic heating has fallen off
  double core_diameter_m = 0.0;     ///< core cross-section for the reference area [m]

  static constexpr ValueRange kPayloadMass = ranges::kNonNegative;
  static constexpr ValueRange kShroudMass = ranges::kNonNegative;
  static constexpr ValueRange kCoreDiameter = ranges::kPositive;
  /// The first rule broken, with the field's path from here ("stage1.throttle",
  /// "boosters.count", "payload_mass_kg"): each element's own ranges, then the payload, shroud and
  /// core diameter, then the final mass: a vehicle whose last element has no inert mass needs a
  /// payload (it would burn out with no mass left). A vehicle without propulsion is an unpowered
  /// body (its payload is its mass). None when every rule holds.
  std::optional<FieldViolation> violation() const;

  /// Gross lift-off weight (mass) [kg]: propellant + inert + payload + shroud + booster masses
  /// (thesis §7.2.3).
  double glow_kg() const;
  /// Core cross-section [m^2].
  double core_reference_area_m2() const;
  /// Cross-section of all attached boosters [m^2].
  double booster_reference_area_m2() const;
  /// Mission time [s] at which stage 2 ignites (NaN without a stage 2).
  double stage2_ignition_s() const;
  /// Mission time [s] of final burnout: when every propulsion element is exhausted.
  double final_burnout_s() const;
  /// Inert mass [kg] of the element that burns last (stage 2, else stage 1, else the boosters):
  /// with the payload, the least mass the vehicle can have at burnout (the shroud may be gone).
  double final_stage_inert_mass_kg() const;
};

}  // namespace theo
