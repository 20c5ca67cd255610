/// TableAtmosphere: interpolation, clamping, hinted search, validation, and the shipped US76 table
/// (studies/atmosphere/us76_1976.csv) against the analytic model.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "engine/models/atmosphere_table.hpp"
#include "engine/models/atmosphere_us76.hpp"
#include "engine/core/config_error.hpp"
#include "io/study/atmosphere_csv.hpp"
#include "io/study/csv_table.hpp"

using theo::TableAtmosphere;

namespace {

/// A table linear in altitude: rho = 1 - z/2e5, P = 1e5 - 0.4 z, T = 300 - 1e-3 z, z in [0, 1e5].
TableAtmosphere linear_table() {
  std::vector<double> z, rho, p, t;
  for (const double v : {0.0, 1000.0, 2500.0, 30000.0, 60000.0, 100000.0}) {
    z.push_back(v);
    rho.push_back(1.0 - v / 2e5);
    p.push_back(1e5 - 0.4 * v);
    t.push_back(300.0 - 1e-3 * v);
  }
  return TableAtmosphere(z, rho, p, t, "linear");
}

}  // namespace

TEST_CASE("table atmosphere: exact on linear data, speed of sound from T") {
  const auto atm = linear_table();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> inside(0.0, 1e5);
  std::size_t hint = 0;
  for (int i = 0; i < 1000; ++i) {
    const double z = inside(rng);
    const auto s = atm.at(z, hint);
    CHECK(s.density_kg_m3 == Approx(1.0 - z / 2e5).margin(1e-14));
    CHECK(s.pressure_pa == Approx(1e5 - 0.4 * z).epsilon(1e-14));
    CHECK(s.temperature_k == Approx(300.0 - 1e-3 * z).epsilon(1e-14));
    CHECK(s.speed_of_sound_m_s == Approx(std::sqrt(1.40 * 8314.32 * s.temperature_k / 28.9644)).epsilon(1e-14));
  }
}

TEST_CASE("table atmosphere: clamped to the end rows outside the table") {
  const auto atm = linear_table();
  std::size_t hint = 0;
  const auto low = atm.at(-5000.0, hint);
  CHECK(low.density_kg_m3 == 1.0);
  CHECK(low.pressure_pa == 1e5);
  CHECK(low.temperature_k == 300.0);
  const auto high = atm.at(1e7, hint);
  CHECK(high.density_kg_m3 == 0.5);
  CHECK(high.pressure_pa == 1e5 - 0.4e5);
  CHECK(high.temperature_k == 200.0);
}

TEST_CASE("table atmosphere: hinted lookups in random order equal fresh-hint lookups") {
  const auto atm = linear_table();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> anywhere(-1e4, 1.1e5);
  std::size_t hint = 0;
  for (int i = 0; i < 2000; ++i) {
    const double z = anywhere(rng);
    std::size_t fresh = 0;
    const auto a = atm.at(z, hint);
    const auto b = atm.at(z, fresh);
    CHECK(a.density_kg_m3 == b.density_kg_m3);
    CHECK(a.pressure_pa == b.pressure_pa);
    CHECK(a.temperature_k == b.temperature_k);
  }
}

TEST_CASE("table atmosphere: rejects bad tables with the expected message") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using V = std::vector<double>;
  CHECK_THROWS_WITH(TableAtmosphere(V{}, V{}, V{}, V{}, "atm.csv"), Catch::Contains("atm.csv") && Catch::Contains("empty"));
  CHECK_THROWS_WITH(TableAtmosphere(V{0, 0}, V{1, 1}, V{1, 1}, V{1, 1}, "atm.csv"),
                    Catch::Contains("atm.csv") && Catch::Contains("strictly increasing"));
  CHECK_THROWS_WITH(TableAtmosphere(V{0, 1}, V{1, nan}, V{1, 1}, V{1, 1}, "atm.csv"),
                    Catch::Contains("density_kg_m3") && Catch::Contains("non-finite"));
  CHECK_THROWS_WITH(TableAtmosphere(V{0, 1}, V{1}, V{1, 1}, V{1, 1}, "atm.csv"),
                    Catch::Contains("2 abscissae but 1 values"));
  CHECK_THROWS_WITH(TableAtmosphere(V{0, 1}, V{1, -1}, V{1, 1}, V{1, 1}, "atm.csv"),
                    Catch::Contains("atm.csv: row 2: density_kg_m3 -1") && Catch::Contains("expected >= 0"));
  CHECK_THROWS_WITH(TableAtmosphere(V{0, 1}, V{1, 1}, V{-2, 1}, V{1, 1}, "atm.csv"),
                    Catch::Contains("atm.csv: row 1: pressure_pa -2") && Catch::Contains("expected >= 0"));
  CHECK_THROWS_WITH(TableAtmosphere(V{0, 1}, V{1, 1}, V{1, 1}, V{1, 0}, "atm.csv"),
                    Catch::Contains("atm.csv: row 2: temperature_k 0") && Catch::Contains("expected > 0"));
  // Zero density and pressure are valid (vacuum above a table's top).
  CHECK_NOTHROW(TableAtmosphere(V{0, 1}, V{1, 0}, V{1, 0}, V{1, 1}, "atm.csv"));
}

TEST_CASE("table atmosphere: shipped us76_1976.csv agrees with the analytic US76 between nodes") {
  // Nodes every 250 m from -5 to 150 km and every 1 km to 1000 km; at nodes the file holds the
  // model's formulas to 9 figures (tolerance 1e-8; compared with Us76Atmosphere::exact, since the
  // tabulated lookup takes the upper limit at 110 km, where the standard's two T laws differ by 3e-4 K). At interval midpoints linear interpolation of an
  // exponential with scale height H errs by about (step / H)^2 / 8, at most 0.03 % here, and T
  // errs by up to a quarter of the slope change times the step where a layer corner falls inside
  // an interval (0.05 % at 47.35 km). Tolerances: rho and P 0.1 %, T 0.06 %.
  const std::string file = THEO_SOURCE_DIR "/studies/atmosphere/us76_1976.csv";
  const auto table = theo::read_table_atmosphere(file);
  const auto nodes = theo::read_csv(file, {"altitude_m"}).column("altitude_m");
  REQUIRE(nodes.front() == -5000.0);
  REQUIRE(nodes.back() == 1.0e6);
  std::size_t hint = 0;
  double worst_rho = 0.0, worst_p = 0.0, worst_t = 0.0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto a = table.at(nodes[i], hint);
    const auto b = theo::Us76Atmosphere::exact(nodes[i]);
    CHECK(a.density_kg_m3 == Approx(b.density_kg_m3).epsilon(1e-8));
    CHECK(a.pressure_pa == Approx(b.pressure_pa).epsilon(1e-8));
    CHECK(a.temperature_k == Approx(b.temperature_k).epsilon(1e-8));
    if (i + 1 == nodes.size()) break;
    const double mid = 0.5 * (nodes[i] + nodes[i + 1]);
    const auto m = table.at(mid, hint);
    const auto e = theo::Us76Atmosphere::exact(mid);
    worst_rho = std::max(worst_rho, std::abs(m.density_kg_m3 / e.density_kg_m3 - 1.0));
    worst_p = std::max(worst_p, std::abs(m.pressure_pa / e.pressure_pa - 1.0));
    worst_t = std::max(worst_t, std::abs(m.temperature_k / e.temperature_k - 1.0));
  }
  CHECK(worst_rho < 1e-3);
  CHECK(worst_p < 1e-3);
  CHECK(worst_t < 6e-4);
}
