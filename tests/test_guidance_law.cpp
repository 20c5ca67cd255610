/// The guidance law alone (engine/guidance/): the universal-variable conic against Kepler's
/// equation in closed form, and UPFG against the known optimum of the burn it is built for: in a
/// uniform gravity field without air, with the downrange position free, the fuel-optimal thrust
/// direction follows the linear-tangent law tan(theta) = tan(theta_0) - c t (Bryson & Ho, Applied
/// Optimal Control, 1975, §2.7), whose three constants the three terminal conditions (altitude,
/// vertical speed 0, horizontal speed) fix. The test solves that problem by Newton's method on its
/// own quadrature and flies UPFG on the same vehicle: the guided burn takes the optimum's time
/// (the propellant: constant thrust) and its thrust angle follows the optimum's, from the nominal
/// start and from perturbed ones.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <numbers>

#include "engine/guidance/conic_propagation.hpp"
#include "engine/guidance/upfg.hpp"
#include "tests/kepler_orbit.hpp"

namespace {

using namespace theo;
constexpr double kPi = std::numbers::pi;
constexpr double kMu = 3.986004418e14;  // Earth's GM [m^3/s^2] (WGS-84)

// --- A flat world for the linear-tangent problem ------------------------------------------------
// The law's geometry is a sphere's (radial, downrange, plane normal). On a sphere of radius 1e12 m
// a 300 km burn bends the vertical by 3e-7 rad and the level by x^2 / 2R = 0.05 m: flat to well
// below every tolerance below. x: up (radial), y: downrange, z: the plane's normal.
constexpr double kRadius_m = 1e12;
constexpr double kGravity_m_s2 = 1.62;  // the Moon's surface gravity: a lunar-ascent-like burn
// An ascent stage (round numbers of the Apollo LM ascent stage's class: 15.6 kN, Isp 311 s, 4.9 t).
constexpr double kThrust_n = 15600.0;
constexpr double kExhaust_m_s = 311.0 * 9.80665;
constexpr double kFlow_kg_s = kThrust_n / kExhaust_m_s;
constexpr double kStartMass_kg = 4900.0;
constexpr double kDryMass_kg = 2200.0;
// The target: 18.3 km up, level, 1687 m/s (a lunar ascent's insertion).
constexpr double kTargetAltitude_m = 18300.0;
constexpr double kTargetSpeed_m_s = 1687.0;

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitX(), kDownrange = Eigen::Vector3d::UnitY();

struct FlatState {
  double altitude_m, downrange_m, vertical_m_s, horizontal_m_s, mass_kg;
};

/// One RK4 step of the flat-world burn with thrust elevation theta(t) above the horizontal.
template <class Elevation>
FlatState rk4_step(const FlatState& s, double t, double h, Elevation&& elevation) {
  const auto f = [&](double tt, const FlatState& y) {
    const double th = elevation(tt), a = kThrust_n / y.mass_kg;
    return FlatState{y.vertical_m_s, y.horizontal_m_s, a * std::sin(th) - kGravity_m_s2, a * std::cos(th), -kFlow_kg_s};
  };
  const auto add = [](const FlatState& y, const FlatState& k, double c) {
    return FlatState{y.altitude_m + c * k.altitude_m, y.downrange_m + c * k.downrange_m,
                     y.vertical_m_s + c * k.vertical_m_s, y.horizontal_m_s + c * k.horizontal_m_s,
                     y.mass_kg + c * k.mass_kg};
  };
  const FlatState k1 = f(t, s), k2 = f(t + h / 2, add(s, k1, h / 2)), k3 = f(t + h / 2, add(s, k2, h / 2)),
                  k4 = f(t + h, add(s, k3, h));
  FlatState out = s;
  out = add(out, k1, h / 6), out = add(out, k2, h / 3), out = add(out, k3, h / 3), out = add(out, k4, h / 6);
  return out;
}

/// The linear-tangent burn (tan theta = a - c t) for t_f [s] from `s0`: its end state.
FlatState linear_tangent_burn(const FlatState& s0, double a, double c, double t_f) {
  constexpr int kSteps = 20000;
  FlatState s = s0;
  const double h = t_f / kSteps;
  for (int i = 0; i < kSteps; ++i) s = rk4_step(s, i * h, h, [&](double t) { return std::atan(a - c * t); });
  return s;
}

/// The optimum: (a, c, t_f) with altitude, vertical speed 0 and horizontal speed on target, by
/// Newton's method (finite-difference Jacobian) from a guess.
Eigen::Vector3d linear_tangent_optimum(const FlatState& s0, Eigen::Vector3d x) {
  const auto miss = [&](const Eigen::Vector3d& p) {
    const FlatState e = linear_tangent_burn(s0, p[0], p[1], p[2]);
    return Eigen::Vector3d((e.altitude_m - kTargetAltitude_m) / 1000.0, e.vertical_m_s / 10.0,
                           (e.horizontal_m_s - kTargetSpeed_m_s) / 10.0);
  };
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector3d f = miss(x);
    if (f.norm() < 1e-11) break;
    Eigen::Matrix3d jac;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d xp = x;
      const double d = 1e-6 * std::max(1.0, std::abs(x[k]));
      xp[k] += d;
      jac.col(k) = (miss(xp) - f) / d;
    }
    x -= jac.partialPivLu().solve(f);
  }
  REQUIRE(miss(x).norm() < 1e-9);
  return x;
}

struct GuidedBurnResult {
  double cutoff_s;
  FlatState end;
  std::vector<std::pair<double, double>> elevation;  ///< (t, theta) at every cycle
};

/// UPFG flown on the flat-world vehicle: RK4 at 0.01 s, a cycle every second, the steering held
/// from t_go < 8 s, the cutoff at the target speed located to 1e-9 s inside its step.
GuidedBurnResult fly_upfg(const FlatState& s0, double out_of_plane_m_s = 0.0) {
  const auto eci_r = [](const FlatState& s) { return Eigen::Vector3d((kRadius_m + s.altitude_m) * kUp + s.downrange_m * kDownrange); };
  double lateral_m_s = out_of_plane_m_s, lateral_m = 0.0;  // the z motion (thrust may correct it)
  const auto eci_v = [&](const FlatState& s) {
    return Eigen::Vector3d(s.vertical_m_s * kUp + s.horizontal_m_s * kDownrange + lateral_m_s * Eigen::Vector3d::UnitZ());
  };
  UpfgTarget target{kRadius_m + kTargetAltitude_m, kTargetSpeed_m_s, 0.0, -Eigen::Vector3d::UnitZ()};
  const GuidanceGravity gravity{0.0, -kGravity_m_s2 * kUp};
  const auto burns = [](const FlatState& s) {
    return std::array<GuidedBurn, 1>{GuidedBurn{kThrust_n, kFlow_kg_s, s.mass_kg, (s.mass_kg - kDryMass_kg) / kFlow_kg_s}};
  };
  FlatState s = s0;
  double t = 0.0;
  UpfgMemory memory = upfg_first_guess(target, t, eci_r(s), eci_v(s), 0.0);
  auto b = burns(s);
  UpfgCycle cycle = upfg_converge(b, target, gravity, t, eci_r(s), eci_v(s), gravity.uniform_m_s2, memory, 1e-6, 200,
                                  [](UpfgTarget&, const UpfgMemory&) {});
  REQUIRE(cycle.valid);
  GuidedBurnResult out;
  bool held = false;
  constexpr double kStep_s = 0.01;
  constexpr int kStepsPerCycle = 100;
  while (true) {
    const UpfgSteering steer = cycle.steering;
    const auto direction = [&](double tt) { return Eigen::Vector3d(steer.command(tt).normalized()); };
    const auto elevation = [&](double tt) {
      const Eigen::Vector3d d = direction(tt);
      return std::atan2(d.dot(kUp), d.dot(kDownrange));
    };
    out.elevation.emplace_back(t, elevation(t));
    for (int k = 0; k < kStepsPerCycle; ++k) {
      const auto speed = [&](const FlatState& y) { return std::hypot(y.vertical_m_s, y.horizontal_m_s, lateral_m_s); };
      FlatState next = rk4_step(s, t, kStep_s, elevation);
      if (speed(next) >= kTargetSpeed_m_s) {  // the cutoff inside this step: bisect its length
        double lo = 0.0, hi = kStep_s;
        while (hi - lo > 1e-9) {
          const double mid = 0.5 * (lo + hi);
          (speed(rk4_step(s, t, mid, elevation)) >= kTargetSpeed_m_s ? hi : lo) = mid;
        }
        out.cutoff_s = t + hi;
        out.end = rk4_step(s, t, hi, elevation);
        return out;
      }
      // The out-of-plane component flies along (the law's thrust has a z part when it corrects it).
      const double az = kThrust_n / s.mass_kg * direction(t + 0.5 * kStep_s).z();
      lateral_m += kStep_s * (lateral_m_s + 0.5 * kStep_s * az);
      lateral_m_s += kStep_s * az;
      s = next;
      t += kStep_s;
      REQUIRE(t < 1000.0);
    }
    if (!held) {
      b = burns(s);
      Eigen::Vector3d r = eci_r(s) + lateral_m * Eigen::Vector3d::UnitZ();
      cycle = upfg_cycle(b, target, gravity, t, r, eci_v(s), gravity.uniform_m_s2, memory);
      REQUIRE(cycle.valid);
      held = cycle.t_go_s < 8.0;
    }
  }
}

const FlatState kNominalStart{500.0, 0.0, 20.0, 50.0, kStartMass_kg};

}  // namespace

TEST_CASE("conic propagation: Kepler's equation on an ellipse, forward and back, and a hyperbola's invariants",
          "[guidance][conic]") {
  const test::Elements el{8000e3, 0.15, 51.6 * kPi / 180, 30.0 * kPi / 180, 40.0 * kPi / 180, 10.0 * kPi / 180};
  Eigen::Vector3d r0, v0;
  test::kepler_state(el, kMu, r0, v0);
  const double n = std::sqrt(kMu / (el.a * el.a * el.a));
  for (double dt : {60.0, 1800.0, 9000.0, -2500.0}) {
    test::Elements later = el;
    later.mean_anomaly += n * dt;
    Eigen::Vector3d r1, v1;
    test::kepler_state(later, kMu, r1, v1);
    const ConicState c = propagate_conic(r0, v0, dt, kMu);
    REQUIRE(c.converged);
    CHECK((c.r_m - r1).norm() < 1e-5);   // 1e-12 of the orbit's size
    CHECK((c.v_m_s - v1).norm() < 1e-8);
    // A warm start from the solution takes the same universal anomaly.
    const ConicState warm = propagate_conic(r0, v0, dt, kMu, c.universal_anomaly_sqrt_m);
    CHECK((warm.r_m - c.r_m).norm() < 1e-6);
  }
  // A hyperbola (1.5 times escape speed): energy and angular momentum are conserved.
  const Eigen::Vector3d r = {7000e3, 0.0, 0.0}, v = {0.0, 1.5 * std::sqrt(2.0 * kMu / 7000e3), 1000.0};
  const ConicState h = propagate_conic(r, v, 20000.0, kMu);
  REQUIRE(h.converged);
  const auto energy = [](const Eigen::Vector3d& rr, const Eigen::Vector3d& vv) { return 0.5 * vv.squaredNorm() - kMu / rr.norm(); };
  CHECK(std::abs(energy(h.r_m, h.v_m_s) / energy(r, v) - 1.0) < 1e-11);
  CHECK((h.r_m.cross(h.v_m_s) - r.cross(v)).norm() / r.cross(v).norm() < 1e-11);
  CHECK(h.r_m.norm() > 10.0 * r.norm());
}

TEST_CASE("upfg: the linear-tangent optimum of a uniform-gravity burn, in time and in steering", "[guidance][upfg]") {
  const GuidedBurnResult guided = fly_upfg(kNominalStart);
  // Newton from the guided solution's start (tan theta there, its rate, its cutoff): the optimum
  // is checked against its own equations, the guess only saves iterations.
  const double th0 = guided.elevation.front().second, th1 = guided.elevation[1].second;
  const double rate = -(std::tan(th1) - std::tan(th0)) / (guided.elevation[1].first - guided.elevation[0].first);
  const Eigen::Vector3d opt = linear_tangent_optimum(kNominalStart, {std::tan(th0), rate, guided.cutoff_s});
  INFO("optimum: tan(theta0) " << opt[0] << ", c " << opt[1] << " 1/s, t_f " << opt[2] << " s; guided cutoff "
                               << guided.cutoff_s << " s");
  // The guided burn is on target ...
  CHECK(std::abs(guided.end.altitude_m - kTargetAltitude_m) < 1.0);
  CHECK(std::abs(guided.end.vertical_m_s) < 0.01);
  // ... and as short as the optimum: within 0.01 % of the burn (0.03 s, 1.5 kg of 1000 kg burned).
  CHECK(std::abs(guided.cutoff_s - opt[2]) < 1e-4 * opt[2]);
  // Its thrust elevation follows the optimum's linear tangent at every cycle, to 0.5 deg: UPFG
  // solves its steering to first order in the thrust's turning angle (Equation Document 24's phi
  // terms), and the burn's propellant is second order in a steering error (hence the time's 1e-4).
  double worst_rad = 0.0;
  for (const auto& [t, theta] : guided.elevation) worst_rad = std::max(worst_rad, std::abs(theta - std::atan(opt[0] - opt[1] * t)));
  INFO("worst elevation difference " << worst_rad * 180 / kPi << " deg");
  CHECK(worst_rad < 0.5 * kPi / 180);
}

TEST_CASE("upfg: converges from perturbed starts to the same target", "[guidance][upfg]") {
  const std::array<FlatState, 5> starts{{
      {200.0, 0.0, 5.0, 0.0, kStartMass_kg},        // nearly at rest
      {1500.0, 0.0, 40.0, 120.0, kStartMass_kg},    // higher and faster
      {500.0, 0.0, -15.0, 50.0, kStartMass_kg},     // sinking
      {500.0, 0.0, 20.0, 300.0, 4500.0},            // later in the burn
      {500.0, 0.0, 80.0, 10.0, kStartMass_kg},      // steep
  }};
  for (const FlatState& s0 : starts) {
    const GuidedBurnResult g = fly_upfg(s0);
    INFO("start " << s0.altitude_m << " m, " << s0.vertical_m_s << " / " << s0.horizontal_m_s << " m/s; cutoff "
                  << g.cutoff_s << " s");
    CHECK(std::abs(g.end.altitude_m - kTargetAltitude_m) < 1.0);
    CHECK(std::abs(g.end.vertical_m_s) < 0.01);
    // From each start the guided burn is the optimum from that start.
    const Eigen::Vector3d opt = linear_tangent_optimum(
        s0, {std::tan(g.elevation.front().second),
             -(std::tan(g.elevation[1].second) - std::tan(g.elevation[0].second)), g.cutoff_s});
    CHECK(std::abs(g.cutoff_s - opt[2]) < 1e-4 * opt[2]);
  }
  // An out-of-plane velocity (10 m/s) is steered out: the law flies back into its target plane.
  const GuidedBurnResult side = fly_upfg(kNominalStart, 10.0);
  CHECK(std::abs(side.end.altitude_m - kTargetAltitude_m) < 1.0);
}
