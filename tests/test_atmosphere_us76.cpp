/// U.S. Standard Atmosphere 1976 against the standard's published values (NOAA-S/T 76-1562):
/// Table 4 (layer bases: T_M,b and P_b, 7 significant figures), Table I (geometric altitude:
/// T 5-6 figures, P and rho 5 figures below 86 km and P 5 / rho 4 figures above).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/models/atmosphere_us76.hpp"
#include "engine/models/us76_constants.hpp"

namespace {

using theo::Us76Atmosphere;
namespace us76 = theo::us76;

/// Geometric altitude [m] of geopotential altitude h [m'] (inverse of H = r0 Z / (r0 + Z)).
double geometric_m(double h_m) { return us76::kEarthRadius_m * h_m / (us76::kEarthRadius_m - h_m); }

struct Published {
  double altitude_m;  ///< geometric [m]
  double temperature_k, pressure_pa, density_kg_m3;
  double pressure_tol, density_tol;  ///< relative tolerances [-]
};

void check(const Published& row, double temperature_tol) {
  const auto s = Us76Atmosphere{}.at(row.altitude_m);
  INFO("Z = " << row.altitude_m << " m");
  CHECK(s.temperature_k == Approx(row.temperature_k).epsilon(temperature_tol));
  CHECK(s.pressure_pa == Approx(row.pressure_pa).epsilon(row.pressure_tol));
  CHECK(s.density_kg_m3 == Approx(row.density_kg_m3).epsilon(row.density_tol));
}

}  // namespace

TEST_CASE("us76: layer bases match Table 4 (T, P) and Table I (rho)") {
  // Geopotential bases 0, 11, 20, 32, 47, 51, 71, 84.852 km'. Tolerances: T 0.01 %, P 1e-5
  // (7 figures published), rho 1e-4 (5 figures; the last base, 86 km, has 4: 2e-4).
  // At 84.852 km' the kinetic T = T_M M/M0 = 186.946 K * 0.999579 (Table I: 186.87 K).
  const std::vector<Published> bases = {
      {geometric_m(0.0), 288.15, 101325.0, 1.2250, 1e-5, 1e-4},
      {geometric_m(11000.0), 216.65, 22632.06, 0.36392, 1e-5, 1e-4},
      {geometric_m(20000.0), 216.65, 5474.889, 0.088035, 1e-5, 1e-4},
      {geometric_m(32000.0), 228.65, 868.0187, 0.013225, 1e-5, 1e-4},
      {geometric_m(47000.0), 270.65, 110.9063, 1.4275e-3, 1e-5, 1e-4},
      {geometric_m(51000.0), 270.65, 66.93887, 8.6160e-4, 1e-5, 1e-4},
      {geometric_m(71000.0), 214.65, 3.956420, 6.4211e-5, 1e-5, 1e-4},
      {geometric_m(84852.0), 186.87, 0.3733836, 6.958e-6, 1e-5, 2e-4},
  };
  for (const auto& row : bases) check(row, 1e-4);
  CHECK(geometric_m(84852.0) == Approx(86000.0).margin(0.5));
}

TEST_CASE("us76: inside every layer below 86 km matches Table I") {
  // Points inside each of the seven layers (and -5 km, the standard's bottom). Tolerances:
  // T 0.01 %, P and rho 0.1 % (5 figures published), speed of sound 0.01 % (5 figures).
  const std::vector<Published> rows = {
      {-5000.0, 320.676, 1.7776e5, 1.9311, 1e-3, 1e-3},  {5000.0, 255.676, 5.4048e4, 7.3643e-1, 1e-3, 1e-3},
      {10000.0, 223.252, 2.6500e4, 4.1351e-1, 1e-3, 1e-3}, {15000.0, 216.650, 1.2111e4, 1.9476e-1, 1e-3, 1e-3},
      {25000.0, 221.552, 2.5492e3, 4.0084e-2, 1e-3, 1e-3}, {30000.0, 226.509, 1.1970e3, 1.8410e-2, 1e-3, 1e-3},
      {40000.0, 250.350, 2.8714e2, 3.9957e-3, 1e-3, 1e-3}, {50000.0, 270.650, 7.9779e1, 1.0269e-3, 1e-3, 1e-3},
      {60000.0, 247.021, 2.1958e1, 3.0968e-4, 1e-3, 1e-3}, {70000.0, 219.585, 5.2209, 8.2829e-5, 1e-3, 1e-3},
      {75000.0, 208.399, 2.3881, 3.9921e-5, 1e-3, 1e-3},  {80000.0, 198.639, 1.0524, 1.8458e-5, 1e-3, 1e-3},
  };
  for (const auto& row : rows) check(row, 1e-4);
  // Speed of sound (Table I, from T_M): -5, 0, 15, 50 and 85 km.
  CHECK(Us76Atmosphere{}.at(-5000.0).speed_of_sound_m_s == Approx(358.99).epsilon(1e-4));
  CHECK(Us76Atmosphere{}.at(0.0).speed_of_sound_m_s == Approx(340.29).epsilon(1e-4));
  CHECK(Us76Atmosphere{}.at(15000.0).speed_of_sound_m_s == Approx(295.07).epsilon(1e-4));
  CHECK(Us76Atmosphere{}.at(50000.0).speed_of_sound_m_s == Approx(329.80).epsilon(1e-4));
  CHECK(Us76Atmosphere{}.at(85000.0).speed_of_sound_m_s == Approx(275.52).epsilon(1e-4));
  // 85 km: P and rho from Table I; kinetic T = T_M (188.893 K) times M/M0 = 0.999694 (Table 8).
  const auto s85 = Us76Atmosphere{}.at(85000.0);
  CHECK(s85.pressure_pa == Approx(4.4568e-1).epsilon(1e-3));
  CHECK(s85.density_kg_m3 == Approx(8.2196e-6).epsilon(1e-3));
  CHECK(s85.temperature_k == Approx(188.893 * 0.999694).epsilon(1e-5));
}

TEST_CASE("us76: 86-1000 km matches Table I") {
  // T: the standard's closed forms vs Table I's 5 figures, 0.01 %. P: 0.05 % where Table I and the
  // 87-node pressure table agree; 0.35 % at 100 and 105 km, where published values disagree with
  // each other by 0.3 % (the 99/101 km and 105 km entries are not hydrostatically consistent).
  // rho (4 figures; at nodes derived from P and M rounded to 3-4 figures): 0.1 %, 0.25 % at 100 km.
  const std::vector<Published> rows = {
      {86000.0, 186.87, 3.7338e-1, 6.958e-6, 5e-4, 1e-3},   {86500.0, 186.87, 3.4163e-1, 6.366e-6, 5e-4, 1e-3},
      {90000.0, 186.87, 1.8359e-1, 3.416e-6, 5e-4, 1e-3},   {91000.0, 186.87, 1.5381e-1, 2.860e-6, 5e-4, 1e-3},
      {95000.0, 188.42, 7.5966e-2, 1.393e-6, 5e-4, 1e-3},   {100000.0, 195.08, 3.2011e-2, 5.604e-7, 3.5e-3, 2.5e-3},
      {105000.0, 208.84, 1.4521e-2, 2.325e-7, 3.5e-3, 1e-3}, {110000.0, 240.00, 7.1042e-3, 9.708e-8, 5e-4, 1e-3},
      {115000.0, 300.00, 4.0096e-3, 4.289e-8, 5e-4, 1e-3},  {120000.0, 360.00, 2.5382e-3, 2.222e-8, 5e-4, 1e-3},
      {130000.0, 469.27, 1.2505e-3, 8.152e-9, 5e-4, 1e-3},  {140000.0, 559.63, 7.2028e-4, 3.831e-9, 5e-4, 1e-3},
      {150000.0, 634.39, 4.5422e-4, 2.076e-9, 5e-4, 1e-3},  {160000.0, 696.29, 3.0395e-4, 1.233e-9, 5e-4, 1e-3},
      {180000.0, 790.07, 1.5271e-4, 5.194e-10, 5e-4, 1e-3}, {200000.0, 854.56, 8.4736e-5, 2.541e-10, 5e-4, 1e-3},
      {250000.0, 941.33, 2.4767e-5, 6.073e-11, 5e-4, 1e-3}, {300000.0, 976.01, 8.7704e-6, 1.916e-11, 5e-4, 1e-3},
      {350000.0, 990.06, 3.4498e-6, 7.014e-12, 5e-4, 1e-3}, {400000.0, 995.83, 1.4518e-6, 2.803e-12, 5e-4, 1e-3},
      {450000.0, 998.22, 6.4468e-7, 1.184e-12, 5e-4, 1e-3}, {500000.0, 999.24, 3.0236e-7, 5.215e-13, 5e-4, 1e-3},
      {600000.0, 999.85, 8.2130e-8, 1.137e-13, 5e-4, 1e-3}, {700000.0, 999.97, 3.1908e-8, 3.070e-14, 5e-4, 1e-3},
      {800000.0, 999.99, 1.7036e-8, 1.136e-14, 5e-4, 1e-3}, {900000.0, 1000.00, 1.0873e-8, 5.759e-15, 5e-4, 1e-3},
      {1000000.0, 1000.00, 7.5138e-9, 3.561e-15, 5e-4, 1e-3},
  };
  for (const auto& row : rows) check(row, 1e-4);
  // Between pressure nodes (175 km lies between 170 and 180; 985 km between 975 and 1000).
  CHECK(Us76Atmosphere{}.at(175000.0).pressure_pa == Approx(1.7936e-4).epsilon(5e-4));
  CHECK(Us76Atmosphere{}.at(175000.0).density_kg_m3 == Approx(6.339e-10).epsilon(1e-3));
  CHECK(Us76Atmosphere{}.at(985000.0).pressure_pa == Approx(7.9185e-9).epsilon(5e-4));
  CHECK(Us76Atmosphere{}.at(985000.0).density_kg_m3 == Approx(3.797e-15).epsilon(1e-3));
  // Above 86 km the speed of sound is sqrt(gamma R* T / M0) of the kinetic temperature.
  const auto s = Us76Atmosphere{}.at(300000.0);
  CHECK(s.speed_of_sound_m_s ==
        Approx(std::sqrt(1.40 * 8314.32 * s.temperature_k / 28.9644)).epsilon(1e-12));
}

TEST_CASE("us76: no jumps at layer bases, at 86 km or at any pressure-table node") {
  // Left and right limits (1 mm apart) agree to 1e-5 in T, P, rho; the speed of sound steps by
  // sqrt(M/M0) - 1 = -0.021 % at 86 km (T_M below, kinetic T above), allowed 3e-4.
  std::vector<double> joints;
  for (const double h : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0}) joints.push_back(geometric_m(h));
  for (double km = 80.5; km < 86.0; km += 0.5) joints.push_back(km * 1000.0);  // M/M0 nodes
  for (int km = 86; km <= 91; ++km) joints.push_back(km * 1000.0);
  for (int km = 93; km <= 109; km += 2) joints.push_back(km * 1000.0);
  for (int km = 110; km <= 120; ++km) joints.push_back(km * 1000.0);
  for (int km = 125; km <= 150; km += 5) joints.push_back(km * 1000.0);
  for (int km = 160; km <= 500; km += 10) joints.push_back(km * 1000.0);
  for (int km = 525; km <= 1000; km += 25) joints.push_back(km * 1000.0);
  for (const double z : joints) {
    const auto below = Us76Atmosphere{}.at(z - 0.5e-3);
    const auto above = Us76Atmosphere{}.at(z + 0.5e-3);
    INFO("Z = " << z << " m");
    CHECK(above.temperature_k == Approx(below.temperature_k).epsilon(1e-5));
    CHECK(above.pressure_pa == Approx(below.pressure_pa).epsilon(1e-5));
    CHECK(above.density_kg_m3 == Approx(below.density_kg_m3).epsilon(1e-5));
    CHECK(above.speed_of_sound_m_s == Approx(below.speed_of_sound_m_s).epsilon(3e-4));
  }
}

TEST_CASE("us76: density and pressure decrease monotonically, no step above 0.5 %, -5 to 1000 km") {
  // A 10 m scan: the smallest scale height (5.5 km near 90 km) changes rho by 0.2 % per step, so
  // any step above 0.5 % is a discontinuity.
  auto previous = Us76Atmosphere{}.at(-5000.0);
  double worst_step = 0.0;
  bool monotone = true;
  for (double z = -4990.0; z <= 1.0e6; z += 10.0) {
    const auto s = Us76Atmosphere{}.at(z);
    monotone = monotone && s.density_kg_m3 < previous.density_kg_m3 && s.pressure_pa < previous.pressure_pa;
    worst_step = std::max({worst_step, std::abs(std::log(s.density_kg_m3 / previous.density_kg_m3)),
                           std::abs(std::log(s.pressure_pa / previous.pressure_pa)),
                           std::abs(std::log(s.temperature_k / previous.temperature_k))});
    previous = s;
  }
  CHECK(monotone);
  CHECK(worst_step < 5e-3);
}

TEST_CASE("us76: clamped below -5 km, exponential above 1000 km, NaN in gives NaN out") {
  const Us76Atmosphere atm;
  const auto bottom = atm.at(-5000.0);
  for (const double z : {-5000.001, -6000.0, -1.0e7, -std::numeric_limits<double>::infinity()}) {
    const auto s = atm.at(z);
    CHECK(s.temperature_k == bottom.temperature_k);
    CHECK(s.pressure_pa == bottom.pressure_pa);
    CHECK(s.density_kg_m3 == bottom.density_kg_m3);
  }
  // Above 1000 km: T = T_inf = 1000 K and P, rho fall with the hydrostatic scale height at 1000 km,
  // H = R* T / (g M) with g = g0 (r0/(r0+Z))^2 and M = 3.94 kg/kmol (Table I), closed form.
  // Tolerance 1e-5: the model's slope uses T(1000 km) = 999.9997 K from the exponential law.
  const double ratio = us76::kEarthRadius_m / (us76::kEarthRadius_m + 1.0e6);
  const double scale_height_m = 8314.32 * 1000.0 / (9.80665 * ratio * ratio * 3.94);
  const auto top = atm.at(1.0e6);
  for (const double z : {1.0e6 + 1.0, 1.2e6, 2.0e6}) {
    const auto s = atm.at(z);
    const double expected = std::exp(-(z - 1.0e6) / scale_height_m);
    CHECK(s.temperature_k == 1000.0);
    CHECK(s.pressure_pa / top.pressure_pa == Approx(expected).epsilon(1e-5));
    CHECK(s.density_kg_m3 / top.density_kg_m3 == Approx(expected).epsilon(1e-5));
  }
  const auto far = atm.at(std::numeric_limits<double>::infinity());
  CHECK(far.pressure_pa == 0.0);
  CHECK(far.density_kg_m3 == 0.0);
  const auto nan = atm.at(std::numeric_limits<double>::quiet_NaN());
  CHECK(std::isnan(nan.temperature_k));
  CHECK(std::isnan(nan.pressure_pa));
  CHECK(std::isnan(nan.density_kg_m3));
  CHECK(std::isnan(nan.speed_of_sound_m_s));
}

TEST_CASE("us76: the hint is ignored") {
  const Us76Atmosphere atm;
  for (const double z : {-5000.0, 0.0, 50000.0, 86000.0, 150000.0, 1.0e6}) {
    for (const std::size_t start : {std::size_t{0}, std::size_t{7}, std::size_t{123456}}) {
      std::size_t hint = start;
      const auto a = atm.at(z, hint);
      const auto b = atm.at(z);
      CHECK(a.temperature_k == b.temperature_k);
      CHECK(a.pressure_pa == b.pressure_pa);
      CHECK(a.density_kg_m3 == b.density_kg_m3);
      CHECK(a.speed_of_sound_m_s == b.speed_of_sound_m_s);
      CHECK(hint == start);
    }
  }
}

TEST_CASE("us76: the tabulated lookup matches the defining formulas to 1e-8") {
  // Hermite pieces no wider than 1/40 of the local log scale: error bound (1/40)^4/384 = 1e-9
  // relative, measured worst 7e-9 near 110 km (the standard itself publishes 5 significant
  // figures). A 1 m scan walking the cursor up, as a trajectory does, offset by 0.25 m so that it
  // never lands exactly on 110 km, where the standard's T laws differ by 3e-4 K and the formulas
  // take the lower branch; plus every layer base +-1 mm.
  const Us76Atmosphere atm;
  double worst_t = 0, worst_p = 0, worst_rho = 0, worst_a = 0;
  std::size_t hint = 0;
  auto compare = [&](double z) {
    const auto s = atm.at(z, hint);
    const auto e = Us76Atmosphere::exact(z);
    worst_t = std::max(worst_t, std::abs(s.temperature_k / e.temperature_k - 1.0));
    worst_p = std::max(worst_p, std::abs(s.pressure_pa / e.pressure_pa - 1.0));
    worst_rho = std::max(worst_rho, std::abs(s.density_kg_m3 / e.density_kg_m3 - 1.0));
    worst_a = std::max(worst_a, std::abs(s.speed_of_sound_m_s / e.speed_of_sound_m_s - 1.0));
  };
  for (double z = -4999.75; z <= 1.0e6; z += 1.0) compare(z);
  for (const double h : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0}) {
    compare(geometric_m(h) - 1e-3);
    compare(geometric_m(h) + 1e-3);
  }
  INFO("worst relative deviation: T " << worst_t << ", P " << worst_p << ", rho " << worst_rho << ", a " << worst_a);
  CHECK(worst_t < 1e-8);
  CHECK(worst_p < 1e-8);
  CHECK(worst_rho < 1e-8);
  CHECK(worst_a < 1e-8);
}
