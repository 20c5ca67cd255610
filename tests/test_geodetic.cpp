/// Geodetic coordinates: Heikkinen's closed form inverts the textbook geodetic -> Earth-fixed
/// formula everywhere (poles, equator, high altitude), reduces to geocentric coordinates on a
/// sphere, and the NED frame's down is the ellipsoid's inward normal. An initial state converts to
/// ECI as v = v_rel + omega x r.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>

#include "engine/models/geodetic.hpp"
#include "engine/models/initial_state.hpp"
#include "engine/models/planet.hpp"

namespace {

using namespace theo;
constexpr double kDeg = std::numbers::pi / 180.0;
const PlanetConstants kWgs84 = wgs84_constants();
const double kA = kWgs84.equatorial_radius_m, kB = kWgs84.polar_radius_m;

}  // namespace

TEST_CASE("geodetic: closed-form inverse recovers latitude and altitude to 1e-12 rad and 1e-7 m",
          "[geodetic]") {
  for (double lat_deg : {-90.0, -89.999, -60.0, -30.0, -0.5, 0.0, 1e-7, 10.0, 45.0, 75.0, 89.9, 90.0}) {
    for (double lon_deg : {-179.0, -90.0, 0.0, 33.0, 180.0}) {
      for (double h : {0.0, 9144.0, 100000.0, 2.0e6, 3.6e7}) {
        const Geodetic g{lat_deg * kDeg, lon_deg * kDeg, h};
        const Geodetic back = geodetic_from_earth_fixed(earth_fixed_from_geodetic(g, kA, kB), kA, kB);
        INFO("lat " << lat_deg << " lon " << lon_deg << " h " << h);
        CHECK(std::abs(back.latitude_rad - g.latitude_rad) < 1e-12);
        CHECK(std::abs(back.altitude_m - h) < 1e-7 * std::max(1.0, h / 1e6));
        if (std::abs(lat_deg) < 90.0) {
          CHECK(std::abs(std::remainder(back.longitude_rad - g.longitude_rad, 2 * std::numbers::pi)) < 1e-14);
        }
      }
    }
  }
}

TEST_CASE("geodetic: equator and pole in closed form; a sphere gives geocentric values", "[geodetic]") {
  const Geodetic eq = geodetic_from_earth_fixed({kA + 1234.5, 0.0, 0.0}, kA, kB);
  CHECK(eq.latitude_rad == Approx(0.0).margin(1e-15));
  CHECK(eq.altitude_m == Approx(1234.5).epsilon(1e-12));
  const Geodetic pole = geodetic_from_earth_fixed({0.0, 0.0, -(kB + 500.0)}, kA, kB);
  CHECK(pole.latitude_rad == Approx(-std::numbers::pi / 2).epsilon(1e-14));
  CHECK(pole.altitude_m == Approx(500.0).epsilon(1e-9));

  const Eigen::Vector3d r(3.0e6, -4.0e6, 4.5e6);
  const Geodetic s = geodetic_from_earth_fixed(r, kA, kA);
  CHECK(s.latitude_rad == Approx(std::asin(r.z() / r.norm())).epsilon(1e-14));
  CHECK(s.altitude_m == Approx(r.norm() - kA).epsilon(1e-12));
}

TEST_CASE("geodetic: NED is orthonormal and down is the ellipsoid's inward normal", "[geodetic]") {
  const double lat = 37.0 * kDeg, lon = -122.0 * kDeg;
  const NedFrame f = ned_frame(lat, lon);
  CHECK(f.north.cross(f.east).dot(f.down) == Approx(1.0).epsilon(1e-15));
  CHECK(std::abs(f.north.dot(f.east)) < 1e-15);
  const Eigen::Vector3d p = earth_fixed_from_geodetic({lat, lon, 0.0}, kA, kB);
  // Outward normal of x^2/a^2 + y^2/a^2 + z^2/b^2 = 1 is its gradient.
  const Eigen::Vector3d normal = Eigen::Vector3d(p.x() / (kA * kA), p.y() / (kA * kA), p.z() / (kB * kB)).normalized();
  CHECK((f.down + normal).norm() < 1e-15);
}

TEST_CASE("initial state: ECI position on the ellipsoid, inertial velocity v_rel + omega x r",
          "[geodetic][initial_state]") {
  const Planet planet(kWgs84, GravityModelKind::CentralJ2);
  InitialState s;
  s.geodetic_latitude_rad = 0.0;
  s.longitude_rad = 90.0 * kDeg;
  s.geodetic_altitude_m = 1000.0;
  s.velocity_north_m_s = 10.0;
  s.velocity_east_m_s = 100.0;
  s.velocity_down_m_s = -5.0;
  const EciState e = eci_state(s, planet);
  const double r = kA + 1000.0;
  CHECK((e.r - Eigen::Vector3d(0.0, r, 0.0)).norm() < 1e-8);
  // At longitude 90 deg: east is -x, north +z, down -y; Earth rotation adds omega r eastward.
  const Eigen::Vector3d expected(-(100.0 + kWgs84.rotation_rate_rad_s * r), 5.0, 10.0);
  CHECK((e.v - expected).norm() < 1e-10);

  const Planet still(non_rotating(kWgs84), GravityModelKind::CentralJ2);
  CHECK((eci_state(s, still).v - Eigen::Vector3d(-100.0, 5.0, 10.0)).norm() < 1e-12);
}

TEST_CASE("planet choices: sphere, point mass and non-rotating variants change only their constant",
          "[geodetic][planet]") {
  const PlanetConstants c = non_rotating(without_j2(spherical(kWgs84)));
  CHECK(c.polar_radius_m == kA);
  CHECK(c.j2 == 0.0);
  CHECK(c.rotation_rate_rad_s == 0.0);
  CHECK(c.gm_m3_s2 == kWgs84.gm_m3_s2);
  const Planet p(c, GravityModelKind::CentralJ2);
  const Eigen::Vector3d r(4.0e6, 3.0e6, 4.0e6);
  // Point-mass field: -mu r / |r|^3, to rounding (a few ulps of |g|: the model forms mu / |r|^3
  // from 1 / |r| by multiplications, which round differently from one division by |r|^3).
  const Eigen::Vector3d point_mass = -c.gm_m3_s2 / std::pow(r.norm(), 3) * r;
  CHECK((p.gravity(r) - point_mass).norm() < 4.0 * std::numeric_limits<double>::epsilon() * point_mass.norm());
  CHECK(p.altitude_m(r) == Approx(r.norm() - kA).epsilon(1e-14));
}
