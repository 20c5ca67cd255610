/// sine_cosine against glibc's std::sin / std::cos (< 1 ulp) over the pitch law's range and far
/// beyond, at the reduction's quadrant boundaries, and on its fallback (huge and non-finite x).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "engine/core/sine_cosine.hpp"

namespace {
/// |got - expected| in units of ulp(expected), with ulp never below that of 2^-53 (the zeros of
/// sin and cos, where the promise is absolute: 2^-53).
double ulps(double got, double expected) {
  const double ulp = std::max(std::nextafter(std::abs(expected), INFINITY) - std::abs(expected), 0x1p-53);
  return std::abs(got - expected) / ulp;
}
}  // namespace

TEST_CASE("sine_cosine matches std::sin and std::cos to 1 ulp", "[angles]") {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> pitch(-4.0, 4.0), wide(-2.0e5, 2.0e5);
  std::uniform_int_distribution<int> quadrant(-40, 40);
  std::uniform_real_distribution<double> near(-1e-6, 1e-6);
  double worst = 0.0;
  for (int i = 0; i < 300000; ++i) {
    // The pitch law's angles, the whole reduced range, and the quadrant boundaries n pi/2.
    const double x = (i % 3 == 0) ? pitch(rng) : (i % 3 == 1) ? wide(rng)
                                                 : quadrant(rng) * (std::numbers::pi / 2) + near(rng);
    const theo::SineCosine sc = theo::sine_cosine(x);
    worst = std::max({worst, ulps(sc.sin, std::sin(x)), ulps(sc.cos, std::cos(x))});
  }
  INFO("worst deviation: " << worst << " ulp");
  CHECK(worst <= 1.0);
}

TEST_CASE("sine_cosine at closed forms and on its fallback", "[angles]") {
  constexpr double pi = std::numbers::pi;
  CHECK(theo::sine_cosine(0.0).sin == 0.0);
  CHECK(theo::sine_cosine(0.0).cos == 1.0);
  CHECK(theo::sine_cosine(pi / 6).sin == Approx(0.5).epsilon(2.3e-16));
  CHECK(theo::sine_cosine(pi / 3).cos == Approx(0.5).epsilon(2.3e-16));
  CHECK(theo::sine_cosine(-pi / 4).sin == Approx(-std::sqrt(0.5)).epsilon(2.3e-16));
  for (const double x : {1.0e6, -3.0e9, 1.0e300}) {  // beyond the reduced range: std::sin, std::cos
    CHECK(theo::sine_cosine(x).sin == std::sin(x));
    CHECK(theo::sine_cosine(x).cos == std::cos(x));
  }
  CHECK(std::isnan(theo::sine_cosine(std::numeric_limits<double>::quiet_NaN()).sin));
  CHECK(std::isnan(theo::sine_cosine(std::numeric_limits<double>::infinity()).cos));
}

TEST_CASE("sine_cosine_of_sum: a pitch start plus rate * time, within 2^-51 of sin and cos", "[angles]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> start(-0.5, 1.6), turned(-0.785, 0.785);
  double worst = 0.0;
  for (int i = 0; i < 300000; ++i) {
    const double a = start(rng), b = turned(rng);
    const theo::SineCosine sc = theo::sine_cosine_of_sum(a, theo::sine_cosine(a), b);
    // The exact sum a + b is not a double: compare with long double sin and cos of it. Bound: a's sine and
    // cosine and the kernels within 1 ulp each, two products and a sum rounded: <= 2^-51 absolute.
    const long double x = static_cast<long double>(a) + static_cast<long double>(b);
    worst = std::max({worst, std::abs(static_cast<double>(sc.sin - std::sin(x))),
                      std::abs(static_cast<double>(sc.cos - std::cos(x)))});
  }
  INFO("worst absolute deviation: " << worst);
  CHECK(worst <= 0x1p-51);
  // At b = 0 it returns a's values exactly; beyond pi/4 (and for NaN) it falls back.
  const theo::SineCosine at_start = theo::sine_cosine_of_sum(1.2, theo::sine_cosine(1.2), 0.0);
  CHECK(at_start.sin == theo::sine_cosine(1.2).sin);
  CHECK(at_start.cos == theo::sine_cosine(1.2).cos);
  const theo::SineCosine far = theo::sine_cosine_of_sum(0.3, theo::sine_cosine(0.3), 2.5);
  CHECK(far.sin == theo::sine_cosine(2.8).sin);
  CHECK(std::isnan(theo::sine_cosine_of_sum(0.3, theo::sine_cosine(0.3), std::nan("")).cos));
}
