#pragma once
/// The launch vehicle: optional strap-on boosters and up to two liquid core stages, payload and
/// shroud. Covers the thesis's Table 7.1 classes: 2.5-stage (boosters + stage 1 + stage 2),
/// 2-stage (stage 1 + stage 2), 1.5-stage (boosters + stage 1), and booster-as-first-stage
/// (boosters + stage 2, no stage 1). Immutable configuration.
#include <optional>
#include <vector>

#include "engine/models/propulsion.hpp"

namespace theo {

/// What starts and ends a throttle event: mission time, the air-relative Mach number, or the
/// dynamic pressure.
enum class ThrottleTrigger : int {
  Time,             ///< from start_s for duration_s
  Mach,             ///< from when M first reaches start_mach until it reaches end_mach
  DynamicPressure,  ///< while q is above above_dynamic_pressure_pa: down as q rises through it, up as it falls back
};

/// A while during which a liquid stage runs at another throttle (a throttle bucket through max q,
/// as the Shuttle and SLS fly): the engines run at `level` instead of the stage's throttle, then
/// return to it. The while is a time window (`trigger` Time: from `start_s`, mission time, for
/// `duration_s`), a Mach window (Mach: from when the air-relative Mach number first reaches
/// `start_mach` until it reaches `end_mach`) or a dynamic-pressure window (DynamicPressure: while q
/// exceeds `above_dynamic_pressure_pa`). The state-triggered forms (Mach, DynamicPressure) are
/// located by the flight as state events. Thrust and mass flow follow the level as they follow the
/// throttle (the back-pressure loss stays, thesis Eq. 4.6; Isp is the engine's), so the stage burns
/// as long as its propellant lasts.
struct ThrottleEvent {
  double start_s = 0.0;     ///< Time: mission time the level starts [s]
  double duration_s = 0.0;  ///< Time: how long it holds [s]
  double level = 1.0;       ///< fraction of rated vacuum thrust [-]
  ThrottleTrigger trigger = ThrottleTrigger::Time;
  double start_mach = 0.0;  ///< Mach: the Mach number the level starts at [-]
  double end_mach = 0.0;    ///< Mach: the Mach number it ends at [-] (> start_mach)
  double above_dynamic_pressure_pa = 0.0;  ///< DynamicPressure: the level holds while q exceeds this [Pa]
  double end_s() const { return start_s + duration_s; }
  /// Started and ended by the flight's state (Mach, DynamicPressure), not by time.
  bool state_triggered() const { return trigger != ThrottleTrigger::Time; }

  static constexpr ValueRange kStart = ranges::kNonNegative;
  static constexpr ValueRange kDuration = ranges::kPositive;
  static constexpr ValueRange kLevel = LiquidCluster::kThrottle;
  static constexpr ValueRange kMach = ranges::kPositive;
  static constexpr ValueRange kDynamicPressure = ranges::kPositive;
  /// The first field of its trigger's outside its range (start_s, duration_s; start_mach,
  /// end_mach, which must exceed start_mach; above_dynamic_pressure_pa), then level; or none.
  std::optional<FieldViolation> violation() const;
};

/// A liquid core stage.
struct CoreStage {
  LiquidCluster engines;
  double propellant_mass_kg = 0.0;  ///< usable propellant [kg]
  double inert_mass_kg = 0.0;       ///< structure + engines, dropped at separation [kg]
  /// If set, inert mass follows the propellant: m_i = eps m_p / (1 - eps) (thesis §7.2.2).
  std::optional<double> inert_fraction;
  /// Throttle changes; none: the stage burns at its throttle throughout. Either all timed, in time
  /// order and disjoint, or all state-triggered, each armed when the one before it has ended (one
  /// whose start has already passed then starts at once).
  std::vector<ThrottleEvent> throttle_events;

  static constexpr ValueRange kPropellantMass = ranges::kPositive;
  static constexpr ValueRange kInertMass = ranges::kNonNegative;
  static constexpr ValueRange kInertFraction = ranges::kFractionOpen;
  /// The first field outside its range: the engines' (engine_count, throttle, the engine's
  /// vacuum_thrust_n, ...), propellant_mass_kg, inert_fraction, inert_mass_kg, each throttle event's
  /// ("throttle_events[1].level"), the events all timed or all state-triggered, timed ones in time
  /// order and disjoint; or none.
  std::optional<FieldViolation> violation() const;
  /// The engines at throttle `level` (a throttle event's).
  LiquidCluster engines_at(double level) const {
    LiquidCluster c = engines;
    c.throttle = level;
    return c;
  }

  /// Sets the propellant and, if the inert mass is given as a fraction, the inert mass with it.
  void set_propellant_mass(double propellant_kg);

  /// The stage's throttle events are state-triggered: when it burns out is known only in flight.
  bool state_throttled() const {
    return !throttle_events.empty() && throttle_events.front().state_triggered();
  }
  /// How long the stage burns when it ignites at mission time `ignition_s` [s]: until its
  /// propellant is spent at the throttle, and at each event's level while that event holds.
  /// NaN for a state-throttled stage (the flight locates its burnout).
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
  /// core diameter, then stage 2's timed throttle events after a state-throttled stage 1 (their
  /// mission times would depend on its burnout), then the final mass: a vehicle whose last element has no inert mass needs a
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
  /// Mission time [s] at which stage 2 ignites (NaN without a stage 2, or after a state-throttled
  /// stage 1: then stage 1's located burnout).
  double stage2_ignition_s() const;
  /// Mission time [s] of final burnout: when every propulsion element is exhausted (NaN where a
  /// state-throttled stage makes it known only in flight: burnouts_known()).
  double final_burnout_s() const;
  /// Every element's burnout is known before the flight: no core stage is state-throttled.
  bool burnouts_known() const {
    return !(stage1 && stage1->state_throttled()) && !(stage2 && stage2->state_throttled());
  }
  /// Inert mass [kg] of the element that burns last (stage 2, else stage 1, else the boosters):
  /// with the payload, the least mass the vehicle can have at burnout (the shroud may be gone).
  double final_stage_inert_mass_kg() const;
};

}  // namespace theo
