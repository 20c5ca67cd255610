#pragma once
/// Success, partial success and the normalized miss of a burnout (thesis §2.5.1), as one function
/// used by the flight itself and by the post-filter (`theo filter` re-applies other tolerances).
#include "engine/flight/flight_result.hpp"
#include "engine/models/mission.hpp"

namespace theo {

struct TargetMiss {
  double altitude_miss_m;    ///< h - h_target
  double target_altitude_m;  ///< h_target
  double speed_miss_m_s;     ///< v_inertial - v_circular
  double target_speed_m_s;   ///< v_circular at the target altitude
  double fpa_miss_rad;       ///< inertial flight-path angle - 0
};

/// Success: |dh| <= f_h h_t, |dv| <= f_v v_c, |gamma| <= tol; partial: gamma in [min, max];
/// only a flight that reached burnout can be either.
TargetClass classify_target(const TargetMiss& m, FlightStatus status, const SuccessTolerances& tol);
/// RSS of the three misses, each divided by its success tolerance (1 = on the tolerance box).
double normalized_miss(const TargetMiss& m, const SuccessTolerances& tol);
/// Largest of the three |miss| / tolerance: how much of its band the worst miss uses.
double worst_miss_fraction(const TargetMiss& m, const SuccessTolerances& tol);

/// A success whose worst miss uses more than this fraction of its band sits at the edge of a
/// tolerance: a small change of the model or the design may lose it (flag
/// `success_at_tolerance_edge`).
inline constexpr double kToleranceEdgeFraction = 0.9;

}  // namespace theo
