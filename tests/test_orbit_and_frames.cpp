/// Orbit elements, circular speed, inertial/relative velocity, the local frame and the planet's
/// shape and gravity against closed forms.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "engine/models/local_frame.hpp"
#include "engine/models/orbit_elements.hpp"
#include "engine/models/planet.hpp"

namespace {

using namespace theo;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

/// r, v of an orbit with semi-major axis a, eccentricity e, inclination i, node, argument of
/// periapsis and true anomaly nu (perifocal state rotated by 3-1-3 Euler angles).
void state_from_elements(double mu, double a, double e, double i, double raan, double argp, double nu,
                         Eigen::Vector3d& r, Eigen::Vector3d& v) {
  const double p = a * (1 - e * e);
  const double rn = p / (1 + e * std::cos(nu));
  const Eigen::Vector3d r_pf(rn * std::cos(nu), rn * std::sin(nu), 0.0);
  const Eigen::Vector3d v_pf(-std::sqrt(mu / p) * std::sin(nu), std::sqrt(mu / p) * (e + std::cos(nu)), 0.0);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(raan, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(i, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(argp, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  r = R * r_pf;
  v = R * v_pf;
}

}  // namespace

TEST_CASE("orbit: circular speed (thesis Eq. 2.16) is sqrt(mu / r)", "[orbit]") {
  const double mu = 3.986004418e14;
  for (double r : {6378137.0, 6378137.0 + 208000.0, 42164e3}) {
    CHECK(circular_speed_m_s(mu, r) == Approx(std::sqrt(mu / r)).epsilon(1e-15));
  }
  // A known value: 208 km above the equator on WGS-84 GM: sqrt(3.986004418e14 / 6586137) = 7779.53 m/s.
  CHECK(circular_speed_m_s(mu, 6586137.0) == Approx(7779.53).margin(0.01));
}

TEST_CASE("orbit: elements of circular and elliptic states built from known elements", "[orbit]") {
  const double mu = 3.986004418e14;
  Eigen::Vector3d r, v;
  // Circular, 28.5 deg: e = 0 to rounding (1e-12: e is a difference of O(1) unit vectors).
  state_from_elements(mu, 6778e3, 0.0, 28.5 * kDeg, 40 * kDeg, 0.0, 73 * kDeg, r, v);
  OrbitElements el = orbit_elements(r, v, mu);
  CHECK(el.semi_major_axis_m == Approx(6778e3).epsilon(1e-12));
  CHECK(el.eccentricity < 1e-12);
  CHECK(el.inclination_rad == Approx(28.5 * kDeg).epsilon(1e-12));
  CHECK(el.periapsis_radius_m == Approx(6778e3).epsilon(1e-12));
  CHECK(el.apoapsis_radius_m == Approx(6778e3).epsilon(1e-12));
  // Elliptic, several true anomalies (periapsis, apoapsis and in between), retrograde too.
  for (double i_deg : {0.1, 51.6, 97.8, 140.0}) {
    for (double nu_deg : {0.0, 35.0, 180.0, 290.0}) {
      state_from_elements(mu, 12000e3, 0.3, i_deg * kDeg, 200 * kDeg, 75 * kDeg, nu_deg * kDeg, r, v);
      el = orbit_elements(r, v, mu);
      INFO("i = " << i_deg << " deg, nu = " << nu_deg << " deg");
      CHECK(el.semi_major_axis_m == Approx(12000e3).epsilon(1e-12));
      CHECK(el.eccentricity == Approx(0.3).epsilon(1e-12));
      CHECK(el.inclination_rad == Approx(i_deg * kDeg).epsilon(1e-10));
      CHECK(el.periapsis_radius_m == Approx(12000e3 * 0.7).epsilon(1e-12));
      CHECK(el.apoapsis_radius_m == Approx(12000e3 * 1.3).epsilon(1e-12));
    }
  }
  // Hyperbolic: a < 0, apoapsis infinite.
  state_from_elements(mu, -20000e3, 1.4, 10 * kDeg, 0.0, 0.0, 20 * kDeg, r, v);
  el = orbit_elements(r, v, mu);
  CHECK(el.semi_major_axis_m == Approx(-20000e3).epsilon(1e-12));
  CHECK(el.eccentricity == Approx(1.4).epsilon(1e-12));
  CHECK(el.periapsis_radius_m == Approx(20000e3 * 0.4).epsilon(1e-12));
  CHECK(std::isinf(el.apoapsis_radius_m));
}

TEST_CASE("frames: inertial and Earth-relative velocity, v_rel = v - omega x r", "[frames]") {
  const double w = 7.292115e-5, a = 6378137.0;
  const Eigen::Vector3d omega(0, 0, w);
  const Eigen::Vector3d r(1234e3, -5678e3, 2345e3), v(-3000.0, 2500.0, 6100.0);
  CHECK((relative_velocity(r, v, w) - (v - omega.cross(r))).norm() < 1e-12);
  // Round trip.
  CHECK((relative_velocity(r, v, w) + omega.cross(r) - v).norm() < 1e-12);
  // On the pad at the equator (longitude 37 deg): resting on the Earth means v_rel = 0 and the
  // inertial velocity omega * a due east.
  const double lon = 37 * kDeg;
  const Eigen::Vector3d pad(a * std::cos(lon), a * std::sin(lon), 0.0);
  const Eigen::Vector3d v_pad = omega.cross(pad);
  CHECK(relative_velocity(pad, v_pad, w).norm() < 1e-12);
  const LocalFrame f = local_frame(pad);
  CHECK(v_pad.dot(f.east) == Approx(w * a).epsilon(1e-15));  // 465.1 m/s
  CHECK(std::abs(v_pad.dot(f.north)) < 1e-12);
  CHECK(std::abs(v_pad.dot(f.up)) < 1e-12);
  CHECK(w * a == Approx(465.1).margin(0.05));
}

TEST_CASE("frames: local frame is orthonormal and right-handed with azimuth 0 north and 90 east", "[frames]") {
  for (double lat : {-89.0, -30.0, 0.0, 28.4459, 60.0, 89.9}) {
    for (double lon : {-170.0, -80.6, 0.0, 45.0, 135.0}) {
      INFO("lat " << lat << ", lon " << lon);
      const double p = lat * kDeg, l = lon * kDeg;
      const Eigen::Vector3d r = 6.5e6 * Eigen::Vector3d(std::cos(p) * std::cos(l), std::cos(p) * std::sin(l), std::sin(p));
      const LocalFrame f = local_frame(r);
      CHECK(f.up.norm() == Approx(1.0).epsilon(1e-15));
      CHECK(f.east.norm() == Approx(1.0).epsilon(1e-15));
      CHECK(f.north.norm() == Approx(1.0).epsilon(1e-15));
      CHECK(std::abs(f.up.dot(f.east)) < 1e-15);
      CHECK(std::abs(f.up.dot(f.north)) < 1e-15);
      CHECK(std::abs(f.east.dot(f.north)) < 1e-15);
      CHECK((f.east.cross(f.north) - f.up).norm() < 1e-15);  // (east, north, up) right-handed
      // Geographic meaning, from the spherical-coordinate closed forms: east = d r/d lon
      // normalised, north = d r/d lat normalised.
      CHECK((f.east - Eigen::Vector3d(-std::sin(l), std::cos(l), 0.0)).norm() < 1e-14);
      CHECK((f.north - Eigen::Vector3d(-std::sin(p) * std::cos(l), -std::sin(p) * std::sin(l), std::cos(p))).norm() < 1e-14);
      // Compass headings and flight-path angles.
      CHECK(velocity_angles(f, f.north).azimuth_rad == Approx(0.0).margin(1e-15));
      CHECK(velocity_angles(f, f.east).azimuth_rad == Approx(0.5 * kPi).epsilon(1e-15));
      CHECK(velocity_angles(f, -f.north).azimuth_rad == Approx(kPi).epsilon(1e-15));
      CHECK(velocity_angles(f, -f.east).azimuth_rad == Approx(1.5 * kPi).epsilon(1e-15));
      const Eigen::Vector3d ne_up = f.north + f.east + std::sqrt(2.0) * f.up;  // 45 deg up, NE
      CHECK(velocity_angles(f, ne_up).azimuth_rad == Approx(0.25 * kPi).epsilon(1e-14));
      CHECK(velocity_angles(f, ne_up).flight_path_angle_rad == Approx(0.25 * kPi).epsilon(1e-14));
      CHECK(velocity_angles(f, 3.0 * f.up).flight_path_angle_rad == Approx(0.5 * kPi).epsilon(1e-15));
      CHECK(velocity_angles(f, -f.up).flight_path_angle_rad == Approx(-0.5 * kPi).epsilon(1e-15));
    }
  }
}

TEST_CASE("planet: surface radius (thesis Eq. 2.3) and altitude on the ellipsoid", "[planet]") {
  const PlanetConstants c = wgs84_constants();
  const Planet planet(c, GravityModelKind::CentralJ2);
  const double a = c.equatorial_radius_m, b = c.polar_radius_m;
  // Eq. 2.3 as printed: r0 = a b / sqrt(b^2 cos^2 phi + a^2 sin^2 phi).
  const auto eq23 = [&](double phi) {
    return a * b / std::sqrt(b * b * std::cos(phi) * std::cos(phi) + a * a * std::sin(phi) * std::sin(phi));
  };
  CHECK(planet.surface_radius_m(0.0) == Approx(a).epsilon(1e-15));
  CHECK(planet.surface_radius_m(1.0) == Approx(b).epsilon(1e-15));
  CHECK(planet.surface_radius_m(std::sin(45 * kDeg)) == Approx(a * b * std::sqrt(2.0 / (a * a + b * b))).epsilon(1e-15));
  CHECK(planet.surface_radius_m(std::sin(-45 * kDeg)) == Approx(eq23(45 * kDeg)).epsilon(1e-15));
  // At 45 deg on WGS-84: a b sqrt(2/(a^2+b^2)) = 6367417.72 m (evaluated separately).
  CHECK(planet.surface_radius_m(std::sin(45 * kDeg)) == Approx(6367417.72).margin(0.01));
  for (double lat : {-90.0, -60.0, -12.0, 0.0, 28.4459, 45.0, 75.0, 90.0}) {
    for (double lon : {-80.6, 0.0, 120.0}) {
      const double p = lat * kDeg, l = lon * kDeg;
      const double r0 = eq23(p);
      const Eigen::Vector3d r = r0 * Eigen::Vector3d(std::cos(p) * std::cos(l), std::cos(p) * std::sin(l), std::sin(p));
      INFO("lat " << lat << ", lon " << lon);
      // The point is on the ellipsoid x^2/a^2 + y^2/a^2 + z^2/b^2 = 1 (independent of Eq. 2.3).
      CHECK((r.x() * r.x() + r.y() * r.y()) / (a * a) + r.z() * r.z() / (b * b) == Approx(1.0).epsilon(1e-14));
      // Its altitude is zero (1e-6 m: rounding of a 6.4e6 m radius), and 1 km out along the radius 1 km.
      CHECK(std::abs(planet.altitude_m(r)) < 1e-6);
      CHECK(planet.altitude_m(r * (1.0 + 1000.0 / r0)) == Approx(1000.0).margin(1e-6));
    }
  }
}

TEST_CASE("planet: Somigliana gravity at 45 deg is 9.80619920 m/s^2 (with the square root)", "[planet]") {
  // g = ge (1 + k sin^2) / sqrt(1 - e^2 sin^2), ge = 9.7803267714, k = 0.00193185138639,
  // e^2 = 0.00669437999013 (the constants printed in thesis Eq. 2.2). At 45 deg, sin^2 = 1/2:
  // 9.7803267714 * 1.000965925693195 / sqrt(0.996652810004935) = 9.7899737... / 0.9983250...
  // = 9.8061992025. The thesis's Eq. 2.2 omits the square root, which would give 9.8226521232.
  const double g45 = Planet::somigliana_gravity_m_s2(45 * kDeg);
  CHECK(g45 == Approx(9.80619920).margin(5e-9));
  CHECK(std::abs(g45 - 9.8226521232) > 1e-2);
  // The equator and the pole: ge and ge (1 + k) / sqrt(1 - e^2) = 9.8321863685 with these
  // constants (evaluated separately).
  CHECK(Planet::somigliana_gravity_m_s2(0.0) == Approx(9.7803267714).epsilon(1e-15));
  CHECK(Planet::somigliana_gravity_m_s2(90 * kDeg) == Approx(9.8321863685).margin(1e-9));
  // ThesisInverseSquare uses it at h = 0 at every latitude (thesis Eq. 2.4), falling as (r0/r)^2.
  const Planet thesis(wgs84_constants(), GravityModelKind::ThesisInverseSquare);
  const double p = 28.4459 * kDeg;
  const Eigen::Vector3d dir(std::cos(p), 0.0, std::sin(p));
  const double r0 = thesis.surface_radius_m(std::sin(p));
  CHECK(thesis.gravity(r0 * dir).norm() == Approx(g45).epsilon(1e-14));
  CHECK(thesis.gravity((r0 + 200e3) * dir).norm() == Approx(g45 * std::pow(r0 / (r0 + 200e3), 2)).epsilon(1e-14));
  CHECK((thesis.gravity(r0 * dir).normalized() + dir).norm() < 1e-14);  // central
}

TEST_CASE("planet: J2 gravity is minus the gradient of the J2 potential", "[planet]") {
  const PlanetConstants c = wgs84_constants();
  const Planet planet(c, GravityModelKind::CentralJ2);
  const double mu = c.gm_m3_s2, R = c.equatorial_radius_m, J2 = c.j2;
  // U = -mu/r [1 - J2 (R/r)^2 P2(sin phi)], P2(x) = (3x^2 - 1)/2, sin phi = z/r.
  const auto U = [&](const Eigen::Vector3d& r) {
    const double rn = r.norm(), s = r.z() / rn;
    return -mu / rn * (1.0 - J2 * (R / rn) * (R / rn) * 0.5 * (3 * s * s - 1));
  };
  for (const Eigen::Vector3d& r : {Eigen::Vector3d(6378137.0, 0, 0), Eigen::Vector3d(0, 0, 6356752.0),
                                  Eigen::Vector3d(3.1e6, -4.2e6, 3.9e6), Eigen::Vector3d(-5.0e6, 2.0e6, -4.4e6),
                                  Eigen::Vector3d(2.0e7, 1.0e7, 1.5e7)}) {
    // Central differences, step 10 m: truncation ~ g (h/r)^2 ~ 1e-11 m/s^2; rounding
    // ~ eps |U| / h ~ 1e-8 m/s^2. Tolerance 5e-8 m/s^2 absolute, i.e. ~5e-6 of the J2 term
    // (~1e-2 m/s^2 at the surface), so the J2 part itself is checked.
    const double h = 10.0;
    Eigen::Vector3d grad;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d dp = r, dm = r;
      dp[k] += h;
      dm[k] -= h;
      grad[k] = (U(dp) - U(dm)) / (2 * h);
    }
    const Eigen::Vector3d g = planet.gravity(r);
    INFO("r = " << r.transpose() << ", g = " << g.transpose() << ", -grad U = " << (-grad).transpose());
    CHECK((g + grad).norm() < 5e-8);
    // And the J2 part is really there (differs from the point mass by >1e-4 of g near the Earth).
    if (r.norm() < 1e7) CHECK((g + mu / std::pow(r.norm(), 3) * r).norm() > 1e-4 * g.norm());
  }
}
