/// first_positive_root: the first time tau > 0 at which a tau^2 + b tau + c = 0, against roots
/// known in closed form (factored quadratics), the linear limit and the cases without one.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/core/first_positive_root.hpp"

using theo::first_positive_root;

TEST_CASE("first positive root: factored quadratics, either sign of a") {
  // (tau - 2)(tau - 5) = tau^2 - 7 tau + 10: first 2; -(tau - 2)(tau - 5): the same roots.
  CHECK(first_positive_root(1.0, -7.0, 10.0) == Approx(2.0).epsilon(1e-15));
  CHECK(first_positive_root(-1.0, 7.0, -10.0) == Approx(2.0).epsilon(1e-15));
  // (tau + 3)(tau - 4): the positive one, 4; (tau + 3)(tau + 1): none positive.
  CHECK(first_positive_root(1.0, -1.0, -12.0) == Approx(4.0).epsilon(1e-15));
  CHECK(std::isnan(first_positive_root(1.0, 4.0, 3.0)));
  // A double root at 1.5: (tau - 1.5)^2.
  CHECK(first_positive_root(1.0, -3.0, 2.25) == Approx(1.5).epsilon(1e-15));
}

TEST_CASE("first positive root: nearly linear motion keeps its digits, a = 0 is the line") {
  // M = 0.8 + 0.02 tau + 1e-12 tau^2 reaches 0.85 at tau = 2.5 less a tau^2 / b (to first order in
  // a): 2.5 - 3.1e-10. The textbook form (-b + sqrt(disc)) / 2a would cancel to noise here.
  const double tau = first_positive_root(1e-12, 0.02, 0.8 - 0.85);
  CHECK(tau == Approx(2.5 - 1e-12 * 2.5 * 2.5 / 0.02).epsilon(1e-13));
  CHECK(first_positive_root(0.0, 0.02, -0.05) == Approx(2.5).epsilon(1e-15));
  CHECK(std::isnan(first_positive_root(0.0, 0.02, 0.05)));  // moving away from it
  CHECK(std::isnan(first_positive_root(0.0, 0.0, -0.05)));  // not moving
}

TEST_CASE("first positive root: a decelerating motion that turns back before the value has none") {
  // 0.02 tau - 0.01 tau^2 peaks at 0.01 (tau = 1): never reaches 0.05.
  CHECK(std::isnan(first_positive_root(-0.01, 0.02, -0.05)));
  // It reaches 0.0075 at tau = 0.5 (and again at 1.5): the first.
  CHECK(first_positive_root(-0.01, 0.02, -0.0075) == Approx(0.5).epsilon(1e-14));
}
