#pragma once
/// The launch vehicle: optional strap-on boosters and up to two liquid core stages, payload and
/// shroud. Covers the thesis's Table 7.1 classes: 2.5-stage (boosters + stage 1 + stage 2),
/// 2-stage (stage 1 + stage 2), 1.5-stage (boosters + stage 1), and booster-as-first-stage
/// (boosters + stage 2, no stage 1). Immutable configuration.
#include <optional>

#include "engine/models/propulsion.hpp"

namespace theo {

/// A liquid core stage.
struct CoreStage {
  LiquidCluster engines;
  double propellant_mass_kg = 0.0;  ///< usable propellant [kg]
  double inert_mass_kg = 0.0;       ///< structure + engines, dropped at separation [kg]
  /// If set, inert mass follows the propellant: m_i = eps m_p / (1 - eps) (thesis §7.2.2).
  std::optional<double> inert_fraction;

  static constexpr ValueRange kPropellantMass = ranges::kPositive;
  static constexpr ValueRange kInertMass = ranges::kNonNegative;
  static constexpr ValueRange kInertFraction = ranges::kFractionOpen;
  /// The first field outside its range: the engines' (engine_count, throttle, the engine's
  /// vacuum_thrust_n, ...), propellant_mass_kg, inert_fraction, inert_mass_kg; or none.
  std::optional<FieldViolation> violation() const;

  /// Sets the propellant and, if the inert mass is given as a fraction, the inert mass with it.
  void set_propellant_mass(double propellant_kg);

  /// Burn duration at constant throttle [s].
  double burn_time_s() const { return propellant_mass_kg / engines.mass_flow_kg_s(); }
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
