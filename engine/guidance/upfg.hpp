#pragma once
/// Unified Powered Flight Guidance (UPFG), the Space Shuttle's explicit closed-loop ascent law,
/// in its standard-ascent form (Brand, Brown & Higgins, "Space Shuttle GN&C Equation Document
/// No. 24: Unified Powered Flight Guidance", NASA CR-128664, 1973), written here from that
/// document's equations: the thrust direction follows the linear-tangent form
///   i_F(t) = unit(lambda + lambda_dot (t - t_lambda)),
/// the fuel-optimal steering for a burn in a uniform field, re-solved every guidance cycle from
/// the vehicle's state, so the gravity and thrust models' errors shrink as the time to go does.
/// Each cycle predicts the burn's thrust integrals (constant thrust per phase, Tsiolkovsky), its
/// gravity effect (a conic through the burn, or a uniform field), the cutoff position, and
/// corrects the velocity to be gained v_go toward the desired cutoff state: radius, speed and
/// flight-path angle in a given plane, the downrange position free.
///
/// Pure and allocation-free: one function of the phases, target, state and the previous cycle's
/// memory. Inertial axes, SI units.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <span>

namespace theo {

/// One burn phase as the law models it: constant thrust and mass flow until its propellant is
/// spent (a stage at its current throttle, vacuum thrust above the sensible atmosphere).
struct GuidedBurn {
  double thrust_n = 0.0;
  double mass_flow_kg_s = 0.0;
  double start_mass_kg = 0.0;  ///< mass at the phase's start [kg] (the current mass for the first)
  double burn_time_s = 0.0;    ///< burn time left in the phase at its mass flow [s]
};

/// The cutoff state the law steers to.
struct UpfgTarget {
  double radius_m = 0.0;                ///< |r| at cutoff [m]
  double speed_m_s = 0.0;               ///< |v| at cutoff [m/s]
  double flight_path_angle_rad = 0.0;   ///< inertial flight-path angle at cutoff [rad]
  /// -unit(r x v) of the target plane (UPFG's i_y: the orbit normal opposite the angular momentum).
  Eigen::Vector3d plane_normal = Eigen::Vector3d::Zero();
};

/// The field the law predicts the burn's gravity effect in: central (a conic of parameter mu) or,
/// with mu 0, uniform (test problems with a closed-form optimum).
struct GuidanceGravity {
  double mu_m3_s2 = 0.0;
  Eigen::Vector3d uniform_m_s2 = Eigen::Vector3d::Zero();
};

/// The thrust direction between two cycles.
struct UpfgSteering {
  Eigen::Vector3d lambda = Eigen::Vector3d::UnitX();        ///< unit direction of v_go [-]
  Eigen::Vector3d lambda_rate_1_s = Eigen::Vector3d::Zero();  ///< its rate [1/s]
  double t_lambda_s = 0.0;                                   ///< the time lambda alone applies [s]
  /// The unnormalized command lambda + lambda_dot (t - t_lambda) at mission time t [s].
  Eigen::Vector3d command(double t_s) const { return lambda + lambda_rate_1_s * (t_s - t_lambda_s); }
};

/// What one cycle leaves for the next (UPFG's "previous" values).
struct UpfgMemory {
  double t_s = 0.0;                                     ///< time of the cycle [s]
  Eigen::Vector3d v_m_s = Eigen::Vector3d::Zero();      ///< velocity at the cycle [m/s]
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d::Zero();  ///< gravity there (the sensed velocity's correction)
  Eigen::Vector3d v_go_m_s = Eigen::Vector3d::Zero();   ///< velocity to be gained by thrust
  Eigen::Vector3d r_bias_m = Eigen::Vector3d::Zero();   ///< the rotating thrust's position correction
  Eigen::Vector3d r_desired_m = Eigen::Vector3d::Zero();   ///< desired cutoff position
  Eigen::Vector3d r_gravity_m = Eigen::Vector3d::Zero();   ///< gravity's second integral over the burn
  Eigen::Vector3d r_predicted_m = Eigen::Vector3d::Zero(); ///< predicted cutoff position
  double t_go_s = 0.0;                                  ///< time to go at the cycle [s]
  double anomaly_sqrt_m = 0.0;                          ///< the conic prediction's warm start
};

struct UpfgCycle {
  UpfgSteering steering;
  double t_go_s = 0.0;
  /// Every quantity finite and the time to go positive: a usable solution.
  bool valid = false;
};

/// -unit(h) (UPFG's i_y) of the orbit plane of inclination `inclination_rad` through position r
/// [m] (inertial axes, z the planet's spin axis), of its two (RAAN solutions) the one whose angular
/// momentum h is nearer `h_now` (unit); none where the latitude of r exceeds what the inclination
/// reaches (|sin(latitude)| > sin(i)).
std::optional<Eigen::Vector3d> plane_normal_of_inclination(const Eigen::Vector3d& r_m, double inclination_rad,
                                                           const Eigen::Vector3d& h_now);

/// The first memory for a burn from (r, v) at t toward `target`: a guess of the cutoff point
/// `range_angle_rad` downrange in the target plane at the target's radius, v_go to the target
/// velocity there, no gravity or bias terms (upfg_converge iterates it to a solution).
UpfgMemory upfg_first_guess(const UpfgTarget& target, double t_s,
                            const Eigen::Vector3d& r_m, const Eigen::Vector3d& v_m_s, double range_angle_rad);

/// One guidance cycle at mission time t [s] from state (r, v) with gravity g there: decrements
/// v_go by the velocity thrust gave since the memory's cycle, solves the steering, predicts the
/// cutoff state and corrects v_go (memory updated). `burns`: the phases from now, the first the
/// one burning.
UpfgCycle upfg_cycle(std::span<const GuidedBurn> burns, const UpfgTarget& target, const GuidanceGravity& gravity,
                     double t_s, const Eigen::Vector3d& r_m, const Eigen::Vector3d& v_m_s,
                     const Eigen::Vector3d& gravity_m_s2, UpfgMemory& memory);

/// Cycles at one instant (no time passes) until the time to go changes by at most
/// `relative_tolerance` of itself from one cycle to the next: the pre-engagement iterations a real
/// UPFG runs before it steers (the cycles in flight go on converging). Before each cycle,
/// retarget(target, memory) may re-aim the target at the memory's predicted cutoff point (an
/// ellipsoid's radius under it). Returns the last cycle, `valid` false if it did not settle within
/// `max_cycles`.
template <class Retarget>
UpfgCycle upfg_converge(std::span<const GuidedBurn> burns, UpfgTarget& target, const GuidanceGravity& gravity,
                        double t_s, const Eigen::Vector3d& r_m, const Eigen::Vector3d& v_m_s,
                        const Eigen::Vector3d& gravity_m_s2, UpfgMemory& memory, double relative_tolerance, int max_cycles,
                        Retarget&& retarget) {
  UpfgCycle c;
  double t_go_before = -1.0;
  for (int k = 0; k < max_cycles; ++k) {
    retarget(target, memory);
    c = upfg_cycle(burns, target, gravity, t_s, r_m, v_m_s, gravity_m_s2, memory);
    if (!c.valid) return c;
    if (std::abs(c.t_go_s - t_go_before) <= relative_tolerance * c.t_go_s) return c;
    t_go_before = c.t_go_s;
  }
  c.valid = false;
  return c;
}

}  // namespace theo
