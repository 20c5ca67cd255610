/// validate() on the configuration types the study loader fills: LaunchSite, SuccessTolerances,
/// StructuralLimits and InitialState state their ranges once; a programmatic caller that sets a
/// bad field gets "<field> = <value>: must be <constraint>", and the study loader reports the same
/// violation at its file and key path (in the study's units, with the value as written).
/// FlightConfig::violation composes every part's rule with its key path, and fly() refuses a
/// configuration built in code that breaks one.
#include <catch2/catch.hpp>

#include "engine/core/config_error.hpp"
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "engine/core/number_text.hpp"
#include "engine/flight/flight.hpp"
#include "engine/models/initial_state.hpp"
#include "engine/models/mission.hpp"
#include "io/study/study.hpp"

namespace {

using namespace theo;
constexpr double kDeg = units::kRadPerDeg;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// One bad value of one field: `set` applies it to a default-constructed T.
template <class T>
struct BadField {
  const char* field;
  std::function<void(T&)> set;
  const char* message;  ///< the full validate() message
};

/// The default T is valid; each bad field alone is refused, naming that field, its value and
/// the constraint.
template <class T>
void check_refusals(const std::vector<BadField<T>>& cases) {
  CHECK_FALSE(T{}.violation());
  CHECK_NOTHROW(T{}.validate());
  for (const BadField<T>& c : cases) {
    T value;
    c.set(value);
    INFO(c.message);
    const auto v = value.violation();
    REQUIRE(v);
    CHECK(std::string(v->field) == c.field);
    CHECK_THROWS_AS(value.validate(), ConfigError);
    CHECK_THROWS_WITH(value.validate(), c.message);
  }
}

}  // namespace

TEST_CASE("LaunchSite::validate refuses each bad field by name", "[validate][study]") {
  check_refusals<LaunchSite>({
      {"geocentric_latitude_rad", [](LaunchSite& s) { s.geocentric_latitude_rad = 2.0; },
       "geocentric_latitude_rad = 2: must be in [-90, 90] deg"},
      {"geocentric_latitude_rad", [](LaunchSite& s) { s.geocentric_latitude_rad = kNan; },
       "geocentric_latitude_rad = nan: must be in [-90, 90] deg"},
      {"longitude_rad", [](LaunchSite& s) { s.longitude_rad = -4.0; }, "longitude_rad = -4: must be in [-180, 360] deg"},
      {"azimuth_rad", [](LaunchSite& s) { s.azimuth_rad = kInf; }, "azimuth_rad = inf: must be in [0, 360) deg"},
      {"azimuth_rad", [](LaunchSite& s) { s.azimuth_rad = 2.0 * units::kPi; }, "azimuth_rad = 6.283185307179586: must be in [0, 360) deg"},
  });
  // The closed ends are admitted: the poles, 360 deg east.
  LaunchSite edge;
  edge.geocentric_latitude_rad = -90.0 * kDeg;
  edge.longitude_rad = 360.0 * kDeg;
  CHECK_FALSE(edge.violation());
}

TEST_CASE("InitialState::validate refuses each bad field by name", "[validate][study]") {
  check_refusals<InitialState>({
      {"geodetic_latitude_rad", [](InitialState& s) { s.geodetic_latitude_rad = -1.6; },
       "geodetic_latitude_rad = -1.6: must be in [-90, 90] deg"},
      {"longitude_rad", [](InitialState& s) { s.longitude_rad = 6.3; }, "longitude_rad = 6.3: must be in [-180, 360] deg"},
      {"geodetic_altitude_m", [](InitialState& s) { s.geodetic_altitude_m = -1.0; },
       "geodetic_altitude_m = -1: must be >= 0 (at or above the ellipsoid)"},
      {"geodetic_altitude_m", [](InitialState& s) { s.geodetic_altitude_m = kInf; },
       "geodetic_altitude_m = inf: must be >= 0 (at or above the ellipsoid)"},
      {"velocity_north_m_s", [](InitialState& s) { s.velocity_north_m_s = kNan; }, "velocity_north_m_s = nan: must be finite"},
      {"velocity_east_m_s", [](InitialState& s) { s.velocity_east_m_s = -kInf; }, "velocity_east_m_s = -inf: must be finite"},
      {"velocity_down_m_s", [](InitialState& s) { s.velocity_down_m_s = kInf; }, "velocity_down_m_s = inf: must be finite"},
  });
}

TEST_CASE("SuccessTolerances::validate refuses each bad field by name", "[validate][study]") {
  check_refusals<SuccessTolerances>({
      {"altitude_fraction", [](SuccessTolerances& t) { t.altitude_fraction = 0.0; }, "altitude_fraction = 0: must be in (0, 1)"},
      {"velocity_fraction", [](SuccessTolerances& t) { t.velocity_fraction = 1.0; }, "velocity_fraction = 1: must be in (0, 1)"},
      {"flight_path_angle_rad", [](SuccessTolerances& t) { t.flight_path_angle_rad = 1.6; },
       "flight_path_angle_rad = 1.6: must be in (0, 90] deg"},
      {"partial_fpa_min_rad", [](SuccessTolerances& t) { t.partial_fpa_min_rad = -kInf; },
       "partial_fpa_min_rad = -inf: must be finite"},
      {"partial_fpa_max_rad", [](SuccessTolerances& t) { t.partial_fpa_max_rad = t.partial_fpa_min_rad; },
       "partial_fpa_max_rad = -0.03490658503988659: must be finite and greater than the partial band's minimum "
       "(partial_fpa_min)"},
      {"partial_fpa_max_rad", [](SuccessTolerances& t) { t.partial_fpa_max_rad = kNan; },
       "partial_fpa_max_rad = nan: must be finite and greater than the partial band's minimum (partial_fpa_min)"},
  });
  SuccessTolerances edge;
  edge.flight_path_angle_rad = 90.0 * kDeg;  // the closed end
  CHECK_FALSE(edge.violation());
}

TEST_CASE("StructuralLimits::validate refuses each bad field by name", "[validate][study]") {
  check_refusals<StructuralLimits>({
      {"max_dynamic_pressure_pa", [](StructuralLimits& l) { l.max_dynamic_pressure_pa = 0.0; },
       "max_dynamic_pressure_pa = 0: must be > 0"},
      {"max_angle_of_attack_rad", [](StructuralLimits& l) { l.max_angle_of_attack_rad = -0.1; },
       "max_angle_of_attack_rad = -0.1: must be in (0, 90] deg"},
      {"angle_of_attack_ceiling_m", [](StructuralLimits& l) { l.angle_of_attack_ceiling_m = kInf; },
       "angle_of_attack_ceiling_m = inf: must be > 0"},
      {"max_q_alpha_pa_rad", [](StructuralLimits& l) { l.max_q_alpha_pa_rad = kNan; }, "max_q_alpha_pa_rad = nan: must be > 0"},
  });
}

TEST_CASE("study loader: each bad launch-site, tolerance and limit key reports its key path and value",
          "[validate][study]") {
  const std::string validation = std::string(THEO_SOURCE_DIR) + "/studies/validation/validation.toml";
  const std::string dropped_sphere = std::string(THEO_SOURCE_DIR) + "/studies/nesc/atmos_01_dropped_sphere.toml";
  const auto refused = [](const std::string& study, const std::string& set, const std::string& message) {
    INFO("--set " << set);
    CHECK_THROWS_WITH(load_study(study, {set}), study + ": " + message);
  };
  refused(validation, "launch_site.geocentric_latitude_deg=90.5",
          "launch_site.geocentric_latitude_deg = 90.5: must be in [-90, 90] deg");
  refused(validation, "launch_site.longitude_deg=-181.0", "launch_site.longitude_deg = -181.0: must be in [-180, 360] deg");
  refused(validation, "tolerances.altitude_fraction=1.0", "tolerances.altitude_fraction = 1.0: must be in (0, 1)");
  refused(validation, "tolerances.velocity_fraction=0", "tolerances.velocity_fraction = 0: must be in (0, 1)");
  refused(validation, "tolerances.flight_path_angle_deg=90.5",
          "tolerances.flight_path_angle_deg = 90.5: must be in (0, 90] deg");
  refused(validation, "tolerances.partial_fpa_max_deg=-3.0",
          "tolerances.partial_fpa_max_deg = -3.0: must be finite and greater than the partial band's minimum "
          "(partial_fpa_min)");
  refused(validation, "limits.max_dynamic_pressure_psf=-800.0", "limits.max_dynamic_pressure_psf = -800.0: must be > 0");
  refused(validation, "limits.max_angle_of_attack_deg=0", "limits.max_angle_of_attack_deg = 0: must be in (0, 90] deg");
  refused(validation, "limits.angle_of_attack_ceiling_m=0", "limits.angle_of_attack_ceiling_m = 0: must be > 0");
  refused(validation, "limits.max_q_alpha_deg_psf=-1", "limits.max_q_alpha_deg_psf = -1: must be > 0");
  refused(dropped_sphere, "initial_state.geodetic_latitude_deg=-91",
          "initial_state.geodetic_latitude_deg = -91: must be in [-90, 90] deg");
  refused(dropped_sphere, "initial_state.longitude_deg=400", "initial_state.longitude_deg = 400: must be in [-180, 360] deg");
  refused(dropped_sphere, "initial_state.geodetic_altitude_m=-0.5",
          "initial_state.geodetic_altitude_m = -0.5: must be >= 0 (at or above the ellipsoid)");
  // In range at the ends of the degree ranges, converted to SI as given.
  const Study st = load_study(validation, {"launch_site.geocentric_latitude_deg=-90.0", "limits.max_angle_of_attack_deg=90"});
  CHECK(st.flight.site.geocentric_latitude_rad == -90.0 * kDeg);
  CHECK(st.flight.limits.max_angle_of_attack_rad == 90.0 * kDeg);
}

TEST_CASE("FlightConfig::violation composes its parts' rules with key paths; fly() refuses what breaks one",
          "[config][validate]") {
  const Study st = load_study(std::string(THEO_SOURCE_DIR) + "/studies/validation/validation.toml");
  REQUIRE_FALSE(st.flight.violation());
  const auto refused = [&](const std::function<void(FlightConfig&)>& change, const std::string& message) {
    FlightConfig c = st.flight;
    change(c);
    INFO(message);
    const auto v = c.violation();
    REQUIRE(v);
    CHECK(v->field + " = " + number_text(v->value) + ": must be " + v->constraint == message);
    CHECK_THROWS_WITH(fly(c), message);  // built in code, checked all the same
  };
  refused([](FlightConfig& c) { c.vehicle.stage1->engines.throttle = 1.5; },
          "vehicle.stage1.throttle = 1.5: must be in (0, 1.2]");
  refused([](FlightConfig& c) { c.vehicle.stage2->engines.engine.vacuum_isp_s = 0; },
          "vehicle.stage2.vacuum_isp_s = 0: must be > 0");
  refused([](FlightConfig& c) { c.vehicle.boosters->count = 0; }, "vehicle.boosters.count = 0: must be an integer >= 1");
  refused([](FlightConfig& c) { c.pitch.secondary[1].start_s = 120; },
          "pitch.secondary[1].start_s = 120: must be >= the end of pitch.secondary[0] (ends at 133 s): events may "
          "not overlap");
  refused([](FlightConfig& c) { c.pitch.primary.duration_s = 0; }, "pitch.primary.duration_s = 0: must be > 0");
  refused([](FlightConfig& c) { c.target.altitude_m = -1; }, "target.altitude_m = -1: must be > 0");
  refused([](FlightConfig& c) { c.shroud.heating_k_factor = 0; }, "shroud.heating_k_factor = 0: must be > 0");
  refused([](FlightConfig& c) { c.max_flight_time_s = kNan; }, "max_flight_time_s = nan: must be > 0");
  refused(
      [](FlightConfig& c) {
        c.vehicle.boosters.reset();
        c.integrator.relative_tolerance_after_boosters = 1e-6;
      },
      "integrator.relative_tolerance_after_boosters = 1e-06: must be unset: the vehicle has no boosters to separate");
}
