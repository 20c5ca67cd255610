#include "engine/flight/flight_result.hpp"

namespace theo {

std::string_view to_string(FlightStatus s) {
  switch (s) {
    case FlightStatus::Burnout: return "burnout";
    case FlightStatus::NoLiftoff: return "no_liftoff";
    case FlightStatus::GroundImpact: return "ground_impact";
    case FlightStatus::TimeLimit: return "time_limit";
    case FlightStatus::NonFinite: return "non_finite";
    case FlightStatus::PitchBeforeLiftoff: return "pitch_before_liftoff";
    case FlightStatus::IntegratorFailure: return "integrator_failure";
    case FlightStatus::GuidanceFailure: return "guidance_failure";
  }
  return "unknown";
}

std::string_view to_string(GuidanceStatus s) {
  switch (s) {
    case GuidanceStatus::OpenLoop: return "open_loop";
    case GuidanceStatus::NotEngaged: return "not_engaged";
    case GuidanceStatus::Cutoff: return "cutoff";
    case GuidanceStatus::Depleted: return "depleted";
    case GuidanceStatus::NoConvergence: return "no_convergence";
    case GuidanceStatus::BoostersAttached: return "boosters_attached";
    case GuidanceStatus::Interrupted: return "interrupted";
    case GuidanceStatus::UnreachablePlane: return "unreachable_plane";
  }
  return "unknown";
}

std::string_view to_string(TargetClass c) {
  switch (c) {
    case TargetClass::Fail: return "fail";
    case TargetClass::Partial: return "partial";
    case TargetClass::Success: return "success";
  }
  return "unknown";
}

}  // namespace theo
