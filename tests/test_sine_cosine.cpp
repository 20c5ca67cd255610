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
