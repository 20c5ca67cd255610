/// Table1D: piecewise-linear interpolation, clamping, slope, integral and the hinted search.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "engine/core/config_error.hpp"
#include "engine/core/table1d.hpp"

using theo::ConfigError;
using theo::Table1D;

TEST_CASE("table1d: exact on linear data, clamped outside, exact at nodes") {
  // y = 3x + 2 on uneven nodes: linear interpolation reproduces it to rounding (1e-13 absolute).
  const std::vector<double> x = {-2.0, -0.5, 0.0, 1.0, 4.0, 4.5, 10.0};
  std::vector<double> y;
  for (const double v : x) y.push_back(3.0 * v + 2.0);
  const Table1D t(x, y, "linear");
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> inside(-2.0, 10.0);
  for (int i = 0; i < 1000; ++i) {
    const double v = inside(rng);
    CHECK(t.at(v) == Approx(3.0 * v + 2.0).margin(1e-13));
  }
  for (std::size_t i = 0; i < x.size(); ++i) CHECK(t.at(x[i]) == y[i]);
  CHECK(t.at(-100.0) == y.front());
  CHECK(t.at(100.0) == y.back());
  CHECK(t.at(-std::numeric_limits<double>::infinity()) == y.front());
  CHECK(t.at(std::numeric_limits<double>::infinity()) == y.back());
}

TEST_CASE("table1d: slope is the interval's secant, zero outside the table") {
  const Table1D t({0.0, 1.0, 3.0}, {0.0, 2.0, 1.0}, "kinked");
  std::size_t hint = 0;
  CHECK(t.slope(0.5, hint) == 2.0);
  CHECK(t.slope(2.0, hint) == -0.5);
  CHECK(t.slope(-1.0, hint) == 0.0);
  CHECK(t.slope(5.0, hint) == 0.0);
}

TEST_CASE("table1d: integral is the closed form of the piecewise-linear interpolant") {
  // y = 3x + 2 on [-2, 10]: 1.5 (b^2 - a^2) + 2 (b - a) = 1.5 * 96 + 24 = 168.
  const Table1D linear({-2.0, 1.0, 10.0}, {-4.0, 5.0, 32.0}, "linear");
  CHECK(linear.integral() == Approx(168.0).epsilon(1e-14));
  // |x| on [-1, 2]: 0.5 + 2 = 2.5.
  const Table1D v_shape({-1.0, 0.0, 2.0}, {1.0, 0.0, 2.0}, "abs");
  CHECK(v_shape.integral() == Approx(2.5).epsilon(1e-14));
  const Table1D single({1.0}, {7.0}, "single");
  CHECK(single.integral() == 0.0);
  CHECK(single.at(-3.0) == 7.0);
  CHECK(single.at(3.0) == 7.0);
}

TEST_CASE("table1d: hinted lookups equal unhinted ones in any order") {
  std::vector<double> x, y;
  for (int i = 0; i < 200; ++i) {
    x.push_back(i * 0.37 + 0.01 * i * i);
    y.push_back(std::sin(0.1 * i));
  }
  const Table1D t(x, y, "sine");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> anywhere(x.front() - 5.0, x.back() + 5.0);
  std::size_t hint = 0;
  for (int i = 0; i < 5000; ++i) {
    const double v = anywhere(rng);
    CHECK(t.at(v, hint) == t.at(v));
    CHECK(hint < x.size() - 1);
  }
  std::size_t wild = 1000000;  // a stale cursor beyond the table is still safe
  CHECK(t.at(x[5] + 0.01, wild) == t.at(x[5] + 0.01));
}

TEST_CASE("table1d: rejects bad tables with a message naming the table") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(Table1D({1.0, 2.0}, {1.0}, "drag"), Catch::Contains("drag: 2 abscissae but 1 values"));
  CHECK_THROWS_WITH(Table1D({}, {}, "drag"), Catch::Contains("drag: table is empty"));
  CHECK_THROWS_WITH(Table1D({1.0, 1.0}, {1.0, 2.0}, "drag"),
                    Catch::Contains("drag: row 2") && Catch::Contains("strictly increasing"));
  CHECK_THROWS_WITH(Table1D({2.0, 1.0}, {1.0, 2.0}, "drag"), Catch::Contains("not greater than the previous"));
  CHECK_THROWS_WITH(Table1D({1.0, nan}, {1.0, 2.0}, "drag"), Catch::Contains("row 2 has a non-finite value"));
  CHECK_THROWS_WITH(Table1D({1.0, 2.0}, {inf, 2.0}, "drag"), Catch::Contains("row 1 has a non-finite value"));
  CHECK_THROWS_AS(Table1D({1.0, 2.0}, {1.0}, "drag"), ConfigError);
}
