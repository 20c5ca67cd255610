#include "engine/flight/flight_result_columns.hpp"

#include <array>

namespace theo {

#define THEO_REAL(field, units, text) \
  {#field, units, text, ColumnKind::Real, [](const FlightResult& r) { return r.field; }}
#define THEO_INT(field, units, text) \
  {#field, units, text, ColumnKind::Integer, [](const FlightResult& r) { return double(r.field); }}
#define THEO_FLAG(field, text) \
  {#field, "1", text, ColumnKind::Flag, [](const FlightResult& r) { return r.field ? 1.0 : 0.0; }}

std::span<const ResultColumn> result_columns() {
  static const std::array columns = std::to_array<ResultColumn>({
      {"status", "1", "0 burnout, 1 no_liftoff, 2 ground_impact, 3 time_limit, 4 non_finite, "
                      "5 pitch_before_liftoff, 6 integrator_failure, 7 guidance_failure",
       ColumnKind::Integer, [](const FlightResult& r) { return double(r.status); }},
      {"target_class", "1", "0 fail, 1 partial, 2 success (thesis 2.5.1 tolerances)",
       ColumnKind::Integer, [](const FlightResult& r) { return double(r.target_class); }},
      THEO_REAL(time_s, "s", "burnout (end-of-flight) mission time"),
      THEO_REAL(altitude_m, "m", "burnout altitude above the ellipsoid"),
      THEO_REAL(latitude_rad, "rad", "burnout geocentric latitude"),
      THEO_REAL(longitude_rad, "rad", "burnout longitude, east positive"),
      THEO_REAL(geodetic_altitude_m, "m", "burnout altitude above the ellipsoid along its normal"),
      THEO_REAL(geodetic_latitude_rad, "rad", "burnout geodetic latitude"),
      THEO_REAL(relative_speed_m_s, "m/s", "burnout Earth-relative speed"),
      THEO_REAL(inertial_speed_m_s, "m/s", "burnout inertial speed"),
      THEO_REAL(relative_fpa_rad, "rad", "burnout Earth-relative flight-path angle"),
      THEO_REAL(inertial_fpa_rad, "rad", "burnout inertial flight-path angle"),
      THEO_REAL(relative_azimuth_rad, "rad", "burnout velocity azimuth (compass heading)"),
      THEO_REAL(mass_kg, "kg", "burnout mass"),
      THEO_REAL(semi_major_axis_m, "m", "osculating semi-major axis at burnout"),
      THEO_REAL(eccentricity, "1", "osculating eccentricity at burnout"),
      THEO_REAL(inclination_rad, "rad", "osculating inclination at burnout"),
      THEO_REAL(perigee_altitude_m, "m", "perigee radius minus equatorial radius"),
      THEO_REAL(apogee_altitude_m, "m", "apogee radius minus equatorial radius (inf if unbound)"),
      THEO_REAL(glow_kg, "kg", "gross lift-off mass"),
      THEO_REAL(max_dynamic_pressure_pa, "Pa", "maximum dynamic pressure"),
      THEO_REAL(max_dynamic_pressure_time_s, "s", "time of maximum dynamic pressure"),
      THEO_REAL(max_alpha_rad, "rad", "maximum |angle of attack| below the alpha-limit ceiling"),
      THEO_REAL(max_alpha_time_s, "s", "time of maximum |alpha|"),
      THEO_REAL(max_q_alpha_pa_rad, "Pa rad", "maximum q*|alpha|"),
      THEO_REAL(max_q_alpha_time_s, "s", "time of maximum q*|alpha|"),
      THEO_REAL(max_heating_w_m2, "W/m^2",
                "maximum free-molecular heating indicator k*q*V (thesis Eq. 3.5; drives shroud jettison; "
                "not a wall heat flux)"),
      THEO_REAL(max_heating_time_s, "s", "time of maximum heating indicator"),
      THEO_REAL(max_axial_acceleration_g, "g0",
                "peak axial load factor: sensed (thrust, drag, lift) acceleration along the body axis over "
                "standard gravity 9.80665 m/s^2"),
      THEO_REAL(max_axial_acceleration_time_s, "s", "time of the peak axial load factor"),
      THEO_REAL(dynamic_pressure_margin_pa, "Pa", "max dynamic pressure limit minus max q (negative: exceeded)"),
      THEO_REAL(alpha_margin_rad, "rad", "alpha limit minus max |alpha| below the ceiling (negative: exceeded)"),
      THEO_REAL(q_alpha_margin_pa_rad, "Pa rad", "q*alpha limit minus max q*|alpha| (negative: exceeded)"),
      THEO_REAL(axial_acceleration_margin_g, "g0",
                "axial load factor limit minus its peak (negative: exceeded; inf: no limit)"),
      THEO_REAL(liftoff_thrust_to_weight, "1", "thrust / apparent weight on the pad at ignition"),
      THEO_FLAG(stage1_dry_before_boosters,
                "stage 1 burns out while the boosters still burn: stage 2 ignites and carries the burning "
                "boosters until their separation (thesis 7.3)"),
      THEO_REAL(worst_miss_fraction, "1", "largest |miss| / its success tolerance"),
      THEO_FLAG(success_at_tolerance_edge, "success with a miss using more than kToleranceEdgeFraction of its tolerance band"),
      THEO_REAL(liftoff_time_s, "s", "lift-off time (NaN: never)"),
      THEO_REAL(primary_pitch_start_s, "s", "primary pitch event start"),
      THEO_REAL(primary_pitch_end_s, "s", "primary pitch event end"),
      THEO_REAL(booster_separation_s, "s", "booster separation (NaN: none)"),
      THEO_REAL(stage_separation_s, "s", "stage 1 separation (NaN: none)"),
      THEO_REAL(shroud_jettison_s, "s", "shroud jettison (NaN: never)"),
      {"guidance_status", "1",
       "0 open_loop, 1 not_engaged, 2 cutoff (on the target speed), 3 depleted (propellant out first), "
       "4 no_convergence, 5 boosters_attached, 6 interrupted (the flight ended otherwise: status), "
       "7 unreachable_plane (the target inclination is below the latitude)",
       ColumnKind::Integer, [](const FlightResult& r) { return double(r.guidance_status); }},
      THEO_REAL(guidance_start_s, "s", "closed-loop guidance engaged (NaN: never)"),
      THEO_REAL(guidance_cutoff_s, "s", "guidance's engine cutoff on the target (NaN: none)"),
      THEO_INT(guidance_cycles, "1", "guidance cycles flown after engagement"),
      THEO_REAL(propellant_remaining_kg, "kg",
                "propellant left in the final stage at the end of powered flight: the reserve a guided cutoff "
                "leaves (negative: a guided flight ran dry, minus the propellant its speed deficit needed; NaN: "
                "powered flight did not end with the final stage alone)"),
      THEO_REAL(dv_orbit_m_s, "m/s", "velocity budget: circular speed at the target altitude"),
      THEO_REAL(dv_steering_m_s, "m/s", "velocity budget: steering loss"),
      THEO_REAL(dv_drag_m_s, "m/s", "velocity budget: drag loss"),
      THEO_REAL(dv_gravity_m_s, "m/s", "velocity budget: gravity loss"),
      THEO_REAL(dv_rotation_m_s, "m/s", "velocity budget: Earth-rotation term"),
      THEO_REAL(dv_required_m_s, "m/s", "velocity budget: required (sum)"),
      THEO_REAL(dv_propellant_m_s, "m/s", "velocity budget: delivered by the propellant"),
      THEO_FLAG(dynamic_pressure_ok, "max dynamic pressure within its limit"),
      THEO_FLAG(alpha_ok, "max alpha within its limit"),
      THEO_FLAG(q_alpha_ok, "max q*alpha within its limit"),
      THEO_FLAG(axial_acceleration_ok, "peak axial load factor within its limit (1 without a limit)"),
      THEO_REAL(target_altitude_m, "m", "target altitude"),
      THEO_REAL(target_speed_m_s, "m/s", "circular speed at the target altitude"),
      THEO_REAL(altitude_miss_m, "m", "burnout altitude minus target"),
      THEO_REAL(speed_miss_m_s, "m/s", "burnout inertial speed minus circular speed"),
      THEO_REAL(fpa_miss_rad, "rad", "burnout inertial flight-path angle minus 0"),
      THEO_REAL(normalized_miss, "1", "RSS of the misses divided by their success tolerances"),
      THEO_INT(rhs_evaluations, "1", "right-hand-side evaluations"),
      THEO_INT(steps, "1", "accepted integration steps"),
  });
  return columns;
}

#undef THEO_REAL
#undef THEO_INT
#undef THEO_FLAG

}  // namespace theo
