/// angle_from_sine_cosine against std::atan2 (glibc's is correctly rounded to < 1 ulp) on every
/// branch of its reduction, and the closed forms at the branch points.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "engine/core/angle_from_sine_cosine.hpp"

TEST_CASE("angle_from_sine_cosine matches atan2 to 2 ulp on [0, pi]", "[angles]") {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> angle(0.0, std::numbers::pi);
  std::uniform_real_distribution<double> scale(1e-3, 1e3);
  double worst_ulps = 0.0;
  for (int i = 0; i < 200000; ++i) {
    // Angles spread over [0, pi] plus a dense cluster at small angles (an ascent's alpha).
    const double a = (i % 2 == 0) ? angle(rng) : angle(rng) * 1e-3;
    const double r = scale(rng);
    const double s = r * std::sin(a), c = r * std::cos(a);
    const double expected = std::atan2(s, c);
    const double got = theo::angle_from_sine_cosine(s, c);
    const double ulp = std::nextafter(expected, INFINITY) - expected;
    worst_ulps = std::max(worst_ulps, std::abs(got - expected) / ulp);
  }
  INFO("worst deviation from atan2: " << worst_ulps << " ulp");
  CHECK(worst_ulps <= 2.0);
}

TEST_CASE("angle_from_sine_cosine at the reduction's breakpoints and ends", "[angles]") {
  constexpr double pi = std::numbers::pi;
  CHECK(theo::angle_from_sine_cosine(0.0, 1.0) == 0.0);
  CHECK(theo::angle_from_sine_cosine(1.0, 0.0) == Approx(pi / 2).epsilon(1e-16));
  CHECK(theo::angle_from_sine_cosine(0.0, -1.0) == Approx(pi).epsilon(1e-16));
  CHECK(theo::angle_from_sine_cosine(1.0, 1.0) == Approx(pi / 4).epsilon(2e-16));
  for (const double a : {pi / 8, 3 * pi / 8}) {
    for (const double d : {-1e-15, 0.0, 1e-15}) {
      CHECK(theo::angle_from_sine_cosine(std::sin(a + d), std::cos(a + d)) ==
            Approx(std::atan2(std::sin(a + d), std::cos(a + d))).epsilon(3e-16));
    }
  }
}
