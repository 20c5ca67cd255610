/// ode::integrate_segment on analytic problems, run over every IntegratorMethod (Catch2 GENERATE).
/// Expectations are closed-form solutions; tolerances come from the methods' known error terms
/// (RK4: global O(h^4), Hermite interpolation error h^4/384 |y''''|; DP45: proportional to the
/// requested tolerance), each stated where it is used.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/integrators/ode.hpp"

namespace {

using theo::IntegratorMethod;
using theo::IntegratorOptions;
namespace ode = theo::ode;
constexpr double kPi = std::numbers::pi;

/// Every stepping scheme the driver has: Dormand–Prince alone, Dormand–Prince with RK4(3) on
/// steps forced short by a segment end (the default), fixed-step RK4.
struct Scheme {
  IntegratorMethod method;
  bool low_order_forced_steps;
};
const Scheme kDormandPrince{IntegratorMethod::DormandPrince45, false};
const Scheme kDormandPrinceRk43{IntegratorMethod::DormandPrince45, true};
const Scheme kFixedRk4{IntegratorMethod::FixedRk4, false};

const char* name(Scheme m) {
  if (m.method == IntegratorMethod::FixedRk4) return "FixedRk4";
  return m.low_order_forced_steps ? "DormandPrince45 + RK4(3) forced steps" : "DormandPrince45";
}

/// Options for a scheme: RK4 step `h`, DP45 tolerance `tol` (relative and absolute).
IntegratorOptions options(Scheme m, double h, double tol) {
  IntegratorOptions o;
  o.method = m.method;
  o.low_order_forced_steps = m.low_order_forced_steps;
  o.fixed_step_s = h;
  o.relative_tolerance = tol;
  o.max_step_s = 1.0;
  o.initial_step_s = 0.01;
  return o;
}

template <int N>
ode::ErrorControl<N> control(double tol) {
  ode::ErrorControl<N> ec;
  ec.rtol = tol;
  ec.atol = ode::Vec<N>::Constant(tol);
  return ec;
}

struct NoWitness {
  void operator()(double, const auto&, std::array<double, 0>&) const {}
};

/// Collects every accepted step's dense polynomial.
template <int N>
struct Recorder {
  std::vector<ode::DenseStep<N>> steps;
  void operator()(const ode::DenseStep<N>& d) { steps.push_back(d); }
};

/// Integrates y' = f from (0, y0) to t_end without state events; returns y(t_end).
template <int N, class F>
ode::Vec<N> run(F f, ode::Vec<N> y0, double t_end, const IntegratorOptions& o, double tol,
                ode::StepperState<N>* st_out = nullptr, Recorder<N>* rec = nullptr) {
  NoWitness w;
  Recorder<N> local;
  Recorder<N>& r = rec ? *rec : local;
  ode::StepperState<N> st;
  double t = 0.0;
  const auto res = ode::integrate_segment<N, 0>(f, w, r, t, y0, t_end, o, control<N>(tol), st);
  REQUIRE(res.end == ode::SegmentEnd::ReachedEnd);
  REQUIRE(t == t_end);
  if (st_out) *st_out = st;
  return y0;
}

auto decay = [](double, const ode::Vec<1>& y, ode::Vec<1>& dy) { dy[0] = -y[0]; };
auto oscillator = [](double, const ode::Vec<2>& y, ode::Vec<2>& dy) {
  dy[0] = y[1];
  dy[1] = -y[0];
};

}  // namespace

TEST_CASE("integrators: exponential decay y' = -y matches exp(-t)", "[integrators]") {
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43, kFixedRk4);
  INFO(name(m));
  // RK4, h = 0.01: global error ~ t e^-t h^4 / 120 = 3e-12 at t = 5; DP45 at tol 1e-11: a few
  // tolerances per unit time. Both bounded by 1e-9 relative to exp(-5) = 6.7e-3.
  const double y = run<1>(decay, ode::Vec<1>(1.0), 5.0, options(m, 0.01, 1e-11), 1e-11)[0];
  CHECK(std::abs(y - std::exp(-5.0)) <= 1e-9 * std::exp(-5.0));
}

TEST_CASE("integrators: harmonic oscillator keeps energy and phase over 100 periods", "[integrators]") {
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43, kFixedRk4);
  INFO(name(m));
  // x = cos t, v = -sin t. After 100 periods: RK4 (h = 0.01) loses amplitude by h^6/144 per step
  // (|R(ih)|^2 = 1 - h^6/72), i.e. 2*62832*1e-12/144 = 8.7e-10 in energy, and its phase lags by
  // h^4/120 per unit time = 5.2e-8 rad. DP45 at tol 1e-12 is below both. Bounds: energy 2e-9,
  // position 1e-7 (twice the RK4 estimates; still 1e5x below one step's worth of drift).
  const double t_end = 200.0 * kPi;
  const ode::Vec<2> y = run<2>(oscillator, ode::Vec<2>(1.0, 0.0), t_end, options(m, 0.01, 1e-12), 1e-12);
  const double energy = 0.5 * (y[0] * y[0] + y[1] * y[1]);
  CHECK(std::abs(energy - 0.5) <= 2e-9);
  CHECK(std::abs(y[0] - 1.0) <= 1e-7);
  CHECK(std::abs(y[1] - 0.0) <= 1e-7);  // sin-part: phase error times amplitude 1
}

TEST_CASE("integrators: a linear-in-time right-hand side is integrated exactly", "[integrators]") {
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43, kFixedRk4);
  INFO(name(m));
  // y' = a + b t  =>  y = y0 + a t + b t^2 / 2. Both methods integrate polynomials of degree <= 3
  // (RK4: Simpson's rule) exactly, so only rounding remains: 1e-12 relative to |y| ~ 1e3.
  // Deliberately coarse: RK4 h = 0.7, DP45 tolerance 1e-3 (its error estimate is exactly 0 here,
  // so the step grows to max_step_s).
  const double a = 3.0, b = -1.25, y0 = 2.0;
  auto f = [&](double t, const ode::Vec<1>&, ode::Vec<1>& dy) { dy[0] = a + b * t; };
  IntegratorOptions o = options(m, 0.7, 1e-3);
  o.max_step_s = 5.0;
  Recorder<1> rec;
  const double t_end = 37.3;
  const double y = run<1>(f, ode::Vec<1>(y0), t_end, o, 1e-3, nullptr, &rec)[0];
  const auto exact = [&](double t) { return y0 + a * t + 0.5 * b * t * t; };
  CHECK(std::abs(y - exact(t_end)) <= 1e-12 * std::abs(exact(t_end)));
  // The dense output is exact too (Hermite cubic and the DP45 quartic reproduce a quadratic).
  for (const auto& d : rec.steps) {
    const double tm = d.t0 + 0.37 * d.h;
    CHECK(std::abs(d.at(tm)[0] - exact(tm)) <= 1e-12 * std::abs(exact(t_end)));
  }
}

TEST_CASE("integrators: the segment ends exactly on t_end and never evaluates beyond it", "[integrators]") {
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43, kFixedRk4);
  INFO(name(m));
  // A known time event (e.g. a pitch-event end) at an instant that is not a multiple of the step:
  // t must equal it bit for bit, and no right-hand side may be sampled past it (a discontinuity
  // there would otherwise leak into the step).
  double t_max_seen = 0.0;
  auto f = [&](double t, const ode::Vec<1>& y, ode::Vec<1>& dy) {
    t_max_seen = std::max(t_max_seen, t);
    dy[0] = -y[0];
  };
  NoWitness w;
  Recorder<1> rec;
  ode::StepperState<1> st;
  const IntegratorOptions o = options(m, 0.1, 1e-9);
  double t = 0.0;
  ode::Vec<1> y(1.0);
  const double ends[] = {1.0 / 3.0, 0.7, 2.0 / 3.0 + 1.0, 8.7};  // chained segments
  for (double t_end : ends) {
    t_max_seen = 0.0;
    const auto res = ode::integrate_segment<1, 0>(f, w, rec, t, y, t_end, o, control<1>(1e-10), st);
    CHECK(res.end == ode::SegmentEnd::ReachedEnd);
    CHECK(t == t_end);
    CHECK(t_max_seen <= t_end);
    CHECK(rec.steps.back().t_end == t_end);
  }
  // Accuracy across the chained segments. RK4 at h = 0.1: relative global error t h^4 / 120 =
  // 7.3e-6 at t = 8.7 (bound 1e-5 relative). DP45 at rtol = atol = 1e-10 controls the absolute
  // local error once |y| < 1, so the global error is a few tolerances absolute (bound 10 tol).
  const double err = std::abs(y[0] - std::exp(-8.7));
  INFO("error " << err);
  if (m.method == IntegratorMethod::FixedRk4) {
    CHECK(err <= 1e-5 * std::exp(-8.7));
  } else {
    CHECK(err <= 10 * 1e-10);
  }
  // A segment with t_end <= t does nothing.
  const long before = st.rhs_evaluations;
  const auto res = ode::integrate_segment<1, 0>(f, w, rec, t, y, t, o, control<1>(1e-10), st);
  CHECK(res.end == ode::SegmentEnd::ReachedEnd);
  CHECK(st.rhs_evaluations == before);
}

TEST_CASE("integrators: state events are located on the dense output to 1e-8 s", "[integrators]") {
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43, kFixedRk4);
  INFO(name(m));
  // x = cos t. Witness 0: x + 1/2 (root 2 pi / 3); witness 1: x - 1/2 (root pi / 3); witness 2:
  // x (root pi / 2). The earliest root (witness 1) must win. Event-time error = interpolation
  // error / |x'|: RK4 at h = 0.01 with Hermite error h^4/384 = 2.6e-11 (plus global 1e-10), DP45
  // at tol 1e-12: both far below the 1e-8 s required.
  auto witness = [](double, const ode::Vec<2>& y, std::array<double, 3>& g) {
    g = {y[0] + 0.5, y[0] - 0.5, y[0]};
  };
  Recorder<2> rec;
  ode::StepperState<2> st;
  const IntegratorOptions o = options(m, 0.01, 1e-12);
  double t = 0.0;
  ode::Vec<2> y(1.0, 0.0);
  auto res = ode::integrate_segment<2, 3>(oscillator, witness, rec, t, y, 10.0, o, control<2>(1e-12), st);
  REQUIRE(res.end == ode::SegmentEnd::StateEvent);
  CHECK(res.event == 1);
  CHECK(std::abs(t - kPi / 3.0) < 1e-8);
  CHECK(std::abs(y[0] - 0.5) < 1e-8);
  CHECK(std::abs(y[1] + std::sin(kPi / 3.0)) < 1e-8);
  CHECK(rec.steps.back().t_end == t);  // the last step was truncated at the event

  // Continue: witness 1 is now <= 0 and may not fire again; witness 2 (x = 0) comes next. This
  // is the engine's restart pattern (witness re-evaluated at the new segment start).
  res = ode::integrate_segment<2, 3>(oscillator, witness, rec, t, y, 10.0, o, control<2>(1e-12), st);
  REQUIRE(res.end == ode::SegmentEnd::StateEvent);
  CHECK(res.event == 2);
  CHECK(std::abs(t - kPi / 2.0) < 1e-8);
  CHECK(std::abs(y[0]) < 1e-8);
  res = ode::integrate_segment<2, 3>(oscillator, witness, rec, t, y, 10.0, o, control<2>(1e-12), st);
  REQUIRE(res.end == ode::SegmentEnd::StateEvent);
  CHECK(res.event == 0);
  CHECK(std::abs(t - 2.0 * kPi / 3.0) < 1e-8);
}

/// x = cos t (the oscillator from x = 1, v = 0); witness g = x + 1 - depth is positive except
/// within sqrt(2 depth) of t = pi, where x dips below -(1 - depth). With `slopes` the integrator
/// sees g' = v along the flow.
struct DipWitness {
  double depth;
  void operator()(double, const ode::Vec<2>& y, std::array<double, 1>& g) const { g = {y[0] + 1.0 - depth}; }
  void slopes(double, const ode::Vec<2>&, const ode::Vec<2>& dydt, std::array<double, 1>& gdot) const {
    gdot = {dydt[0]};
  }
};
/// The same witness without slopes: only a sign change between step ends is seen.
struct DipWitnessEndsOnly {
  DipWitness w;
  void operator()(double t, const ode::Vec<2>& y, std::array<double, 1>& g) const { w(t, y, g); }
};

TEST_CASE("integrators: a witness dipping below zero and back inside one step is located", "[integrators]") {
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43, kFixedRk4);
  INFO(name(m));
  // A dip of depth 1e-4 lasts 2 sqrt(2e-4) = 0.028 s around pi, a fraction of a step (RK4 h = 0.1;
  // DP45 at 1e-8 takes ~0.1-0.3 s steps here), so both ends of the step across it are positive.
  const double depth = 1e-4;
  const IntegratorOptions o = options(m, 0.1, 1e-8);
  const auto fly = [&](auto witness, double& t, ode::Vec<2>& y) {
    Recorder<2> rec;
    ode::StepperState<2> st;
    t = 0.0;
    y = ode::Vec<2>(1.0, 0.0);
    return ode::integrate_segment<2, 1>(oscillator, witness, rec, t, y, 4.0, o, control<2>(1e-8), st);
  };
  double t = 0.0;
  ode::Vec<2> y;
  // The premise: a sign test of the step ends does not see this dip.
  REQUIRE(fly(DipWitnessEndsOnly{{depth}}, t, y).end == ode::SegmentEnd::ReachedEnd);
  // With slopes: the first root, cos t = -(1 - depth). The event-time error is the dense output's
  // error over |g'| = sin t = 0.014 there: RK4's Hermite h^4/384 = 2.6e-7 gives 2e-5 s; DP45 at
  // 1e-8 less.
  const auto res = fly(DipWitness{depth}, t, y);
  REQUIRE(res.end == ode::SegmentEnd::StateEvent);
  CHECK(res.event == 0);
  CHECK(std::abs(t - std::acos(-(1.0 - depth))) < 1e-4);
  CHECK(std::abs(y[0] + 1.0 - depth) < 1e-6);
  // A witness that comes as close without reaching zero fires nothing.
  CHECK(fly(DipWitness{-depth}, t, y).end == ode::SegmentEnd::ReachedEnd);
}

/// Two witnesses on the oscillator: the dip (DipWitness, depth 1e-4) and x + 1.5, which never
/// fires; with `single`, also one at a time (ode::WitnessWithValue). Counts the calls of each form.
struct CountingWitness {
  bool single;
  int* full_calls;
  int* single_calls;
  static std::array<double, 2> values(const ode::Vec<2>& y) { return {y[0] + 1.0 - 1e-4, y[0] + 1.5}; }
  void operator()(double, const ode::Vec<2>& y, std::array<double, 2>& g) const {
    ++*full_calls;
    g = values(y);
  }
  void slopes(double, const ode::Vec<2>&, const ode::Vec<2>& dydt, std::array<double, 2>& gdot) const {
    gdot = {dydt[0], dydt[0]};
  }
};
struct CountingSingleWitness : CountingWitness {
  double value(double, const ode::Vec<2>& y, int k) const {
    ++*single_calls;
    return values(y)[k];
  }
};

TEST_CASE("integrators: a witness that gives one function alone is asked for it inside steps, events unchanged",
          "[integrators]") {
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43, kFixedRk4);
  INFO(name(m));
  const IntegratorOptions o = options(m, 0.1, 1e-8);
  struct Flown {
    ode::SegmentResult<2> res;
    double t;
    ode::Vec<2> y;
    std::size_t steps;
    int full_calls = 0, single_calls = 0;
  };
  const auto fly = [&](auto make_witness) {
    Flown f;
    const auto witness = make_witness(&f.full_calls, &f.single_calls);
    Recorder<2> rec;
    ode::StepperState<2> st;
    f.t = 0.0;
    f.y = ode::Vec<2>(1.0, 0.0);
    f.res = ode::integrate_segment<2, 2>(oscillator, witness, rec, f.t, f.y, 4.0, o, control<2>(1e-8), st);
    f.steps = rec.steps.size();
    return f;
  };
  const Flown full = fly([](int* a, int* b) { return CountingWitness{false, a, b}; });
  const Flown single = fly([](int* a, int* b) { return CountingSingleWitness{{true, a, b}}; });
  static_assert(ode::WitnessWithValue<CountingSingleWitness, 2> && !ode::WitnessWithValue<CountingWitness, 2>);
  // The dip is found either way (the premise), at the same instant and state, bit for bit:
  // g_k alone is the full call's component k.
  REQUIRE(full.res.end == ode::SegmentEnd::StateEvent);
  REQUIRE(single.res.end == ode::SegmentEnd::StateEvent);
  CHECK(single.res.event == 0);
  CHECK(single.t == full.t);
  CHECK(single.y == full.y);
  CHECK(single.steps == full.steps);
  // Inside steps (the dip search, the root's bracketing) only g_0 is asked for; the full call is
  // made once per step end and once at the segment start.
  CHECK(full.full_calls > static_cast<int>(full.steps) + 1);
  CHECK(single.single_calls == full.full_calls - static_cast<int>(full.steps) - 1);
  CHECK(single.full_calls == static_cast<int>(single.steps) + 1);
}

TEST_CASE("integrators: dense output is accurate in mid-step", "[integrators]") {
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43, kFixedRk4);
  INFO(name(m));
  // y' = -y on [0, 3], coarse: RK4 h = 0.1, DP45 tol 1e-8 (steps ~0.1-0.2).
  Recorder<1> rec;
  run<1>(decay, ode::Vec<1>(1.0), 3.0, options(m, 0.1, 1e-8), 1e-8, nullptr, &rec);
  REQUIRE(rec.steps.size() >= 10);
  for (const auto& d : rec.steps) {
    // Both polynomials interpolate the step's end points exactly.
    CHECK(d.at(d.t0)[0] == Approx(d.y0[0]).epsilon(1e-14));
    CHECK(d.at(d.t0 + d.h)[0] == Approx(d.y1[0]).epsilon(1e-14));
    for (double frac : {0.25, 0.5, 0.75}) {
      const double tm = d.t0 + frac * d.h;
      const double exact = std::exp(-tm);
      double bound;
      if (m.method == IntegratorMethod::FixedRk4) {
        // Cubic Hermite error |y''''(xi)|/4! (t-t0)^2 (t-t1)^2 <= h^4/384 e^-t0 at mid-step, plus
        // the perturbation of its end data by RK4's global error t e^-t h^4/120 <= h^4/326
        // (max of t e^-t is 1/e); bounded by h^4/250.
        const double h4 = d.h * d.h * d.h * d.h;
        bound = h4 / 384.0 * std::exp(-d.t0) * 1.01 + h4 / 250.0;
      } else {
        // Hairer's extension is 4th order: its mid-step error is of the size of the local error
        // the controller allows (<= tol), added to the end points' global error (a fraction of
        // tol on this decaying problem); 5 tol bounds it (about 0.45 tol is seen).
        bound = 5.0 * 1e-8;
      }
      CHECK(std::abs(d.at(tm)[0] - exact) <= bound);
    }
  }
  if (m.method == IntegratorMethod::FixedRk4) {
    // The Hermite bound is sharp (the check above can fail): at the mid-point of the first step
    // the error is close to h^4/384 (the y''''/4! coefficient is 1/24 e^-xi).
    const auto& d = rec.steps.front();
    const double err = std::abs(d.at(0.05)[0] - std::exp(-0.05));
    CHECK(err > 0.5 * 1e-4 / 384.0);
  }
}

TEST_CASE("integrators: convergence order", "[integrators]") {
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43, kFixedRk4);
  INFO(name(m));
  // Oscillator over t = 10 (errors well above rounding).
  const auto err = [&](double h, double tol) {
    const ode::Vec<2> y = run<2>(oscillator, ode::Vec<2>(1.0, 0.0), 10.0, options(m, h, tol), tol);
    return std::hypot(y[0] - std::cos(10.0), y[1] + std::sin(10.0));
  };
  if (m.method == IntegratorMethod::FixedRk4) {
    // 4th order: halving h divides the global error by 2^4 = 16; within [14, 18] allows the
    // O(h^5) remainder at h = 0.1 (10 is a multiple of both steps, no clipped last step).
    const double e1 = err(0.1, 0), e2 = err(0.05, 0);
    INFO("e(0.1) = " << e1 << ", e(0.05) = " << e2);
    CHECK(e1 / e2 > 14.0);
    CHECK(e1 / e2 < 18.0);
  } else {
    // Error-per-step control of a 5th-order step: h ~ tol^(1/5), global error ~ tol^(4/5), so a
    // tenfold tighter tolerance should cut the error ~6x; accept [2.5, 40] (controller safety
    // factors and step clipping make the constant ragged) and require each error below 100 tol.
    const double e1 = err(0, 1e-6), e2 = err(0, 1e-7);
    INFO("e(1e-6) = " << e1 << ", e(1e-7) = " << e2);
    CHECK(e1 / e2 > 2.5);
    CHECK(e1 / e2 < 40.0);
    CHECK(e1 < 100 * 1e-6);
    CHECK(e2 < 100 * 1e-7);
  }
}

TEST_CASE("integrators: StepperState counters are sane", "[integrators]") {
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43, kFixedRk4);
  INFO(name(m));
  ode::StepperState<1> st;
  // y' = -50 y from a too-large first trial step (1 s): the adaptive method must reject.
  auto stiff = [](double, const ode::Vec<1>& y, ode::Vec<1>& dy) { dy[0] = -50.0 * y[0]; };
  IntegratorOptions o = options(m, 0.01, 1e-8);
  o.initial_step_s = 1.0;
  const double y = run<1>(stiff, ode::Vec<1>(1.0), 1.0, o, 1e-8, &st)[0];
  // Both are stable here (RK4 at h*lambda = -0.5); exp(-50) ~ 2e-22, so the result must be tiny.
  CHECK(std::abs(y - std::exp(-50.0)) < 1e-5);
  if (m.method == IntegratorMethod::FixedRk4) {
    // 100 steps of 0.01 (the last one clipped to land on 1.0), 4 evaluations each + the first.
    CHECK(st.accepted_steps == 100);
    CHECK(st.rejected_steps == 0);
    CHECK(st.rhs_evaluations == 1 + 4 * st.accepted_steps);
  } else {
    CHECK(st.accepted_steps > 10);
    CHECK(st.rejected_steps >= 1);
    // FSAL: 6 new evaluations per attempted Dormand–Prince step and 4 per RK4(3) try, plus the
    // first. Only the first trial (1 s, clipped onto t = 1) and the last step are forced, so at
    // most two RK4(3) tries.
    const long tries = st.accepted_steps + st.rejected_steps;
    CHECK(st.low_order_attempts <= (m.low_order_forced_steps ? 2 : 0));
    CHECK(st.rhs_evaluations == 1 + 6 * (tries - st.low_order_attempts) + 4 * st.low_order_attempts);
    CHECK(st.next_h > 0.0);
  }
  // The max_steps guard stops the segment.
  o.max_steps = 5;
  NoWitness w;
  Recorder<1> rec;
  ode::StepperState<1> st2;
  double t = 0.0;
  ode::Vec<1> y0(1.0);
  const auto res = ode::integrate_segment<1, 0>(stiff, w, rec, t, y0, 100.0, o, control<1>(1e-8), st2);
  CHECK(res.end == ode::SegmentEnd::StepFailure);
  CHECK(st2.accepted_steps + st2.rejected_steps == 5);
  CHECK(t < 100.0);
}

TEST_CASE("integrators: a non-finite right-hand side is reported, not integrated", "[integrators]") {
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43, kFixedRk4);
  INFO(name(m));
  // y' = 1/(1 - t) has a pole at t = 1; with t_end = 2 the step that reaches it returns NaN/inf.
  auto pole = [](double t, const ode::Vec<1>&, ode::Vec<1>& dy) {
    dy[0] = t >= 1.0 ? std::numeric_limits<double>::quiet_NaN() : 1.0 / (1.0 - t);
  };
  NoWitness w;
  Recorder<1> rec;
  ode::StepperState<1> st;
  double t = 0.0;
  ode::Vec<1> y(0.0);
  const auto res = ode::integrate_segment<1, 0>(pole, w, rec, t, y, 2.0, options(m, 0.1, 1e-6), control<1>(1e-6), st);
  CHECK((res.end == ode::SegmentEnd::NonFinite || res.end == ode::SegmentEnd::StepFailure));
  CHECK(t < 1.0);
  CHECK(std::isfinite(y[0]));
}

TEST_CASE("integrators: RK4(3)'s embedded estimate is the O(h^4) local error of the RK4 step", "[integrators]") {
  // One step of the oscillator from (1, 0): the estimate h/6 (k4 - f1) must scale as h^4 (halving
  // h divides it by 16, within [14, 18] for the O(h^5) remainder at h = 0.2), and it must bound the
  // true local error of the propagated 4th-order step (which is O(h^5): smaller by a factor ~h).
  ode::ErrorControl<2> ec = control<2>(1.0);
  ec.rtol = 0.0;  // error norm = RMS of the absolute estimate
  const ode::Vec<2> y0(1.0, 0.0);
  const auto estimate = [&](double h, double* true_error) {
    ode::Vec<2> k1;
    oscillator(0.0, y0, k1);
    ode::StepAttempt<2> a;
    ode::DenseStep<2> d;
    ode::classical_rk4_step(oscillator, 0.0, y0, k1, h, &ec, a, d);
    if (true_error) *true_error = std::hypot(a.y1[0] - std::cos(h), a.y1[1] + std::sin(h));
    CHECK(a.evaluations == 4);
    return a.error_norm * std::sqrt(2.0);  // back from RMS to the Euclidean norm
  };
  double e_true = 0.0;
  const double e1 = estimate(0.2, &e_true), e2 = estimate(0.1, nullptr);
  INFO("estimate(0.2) = " << e1 << ", estimate(0.1) = " << e2 << ", true error(0.2) = " << e_true);
  CHECK(e1 / e2 > 14.0);
  CHECK(e1 / e2 < 18.0);
  CHECK(e_true < e1);
}

TEST_CASE("integrators: steps forced short by time events take RK4(3) at 4 evaluations and keep the accuracy", "[integrators]") {
  // The booster-phase situation: a time event every 0.05 s (a thrust-curve breakpoint every
  // 1-4 s of a 600 s flight, scaled to the oscillator's period), far shorter than the step the
  // tolerance allows. y' = oscillator over 10 s in 200 segments at tol 1e-6; the first trial
  // step (1 s) is clipped too, so every step is forced.
  constexpr double kTol = 1e-6;
  const auto fly = [&](bool low_order, ode::StepperState<2>& st) {
    IntegratorOptions o = options(low_order ? kDormandPrinceRk43 : kDormandPrince, 0.0, kTol);
    o.initial_step_s = 1.0;
    NoWitness w;
    Recorder<2> rec;
    double t = 0.0;
    ode::Vec<2> y(1.0, 0.0);
    for (int i = 1; i <= 200; ++i) {
      const auto res = ode::integrate_segment<2, 0>(oscillator, w, rec, t, y, 0.05 * i, o, control<2>(kTol), st);
      REQUIRE(res.end == ode::SegmentEnd::ReachedEnd);
      st.derivative_valid = true;  // the right-hand side is continuous at each segment end (FSAL)
    }
    return std::hypot(y[0] - std::cos(10.0), y[1] + std::sin(10.0));
  };
  ode::StepperState<2> with, without;
  const double e_with = fly(true, with), e_without = fly(false, without);
  INFO("error with RK4(3) " << e_with << ", Dormand-Prince only " << e_without << "; evaluations "
                            << with.rhs_evaluations << " vs " << without.rhs_evaluations);
  // Every step is forced, and RK4(3)'s estimate (the error of its 3rd-order embedded solution,
  // ~5e-3 h^4 = 3e-8 at h = 0.05 for the oscillator) is below tol: all 200 steps are RK4(3),
  // 4 evaluations each (plus the first), against Dormand–Prince's 6.
  CHECK(with.low_order_attempts == 200);
  CHECK(with.rejected_steps == 0);
  CHECK(with.rhs_evaluations == 1 + 4 * 200);
  CHECK(without.rhs_evaluations == 1 + 6 * 200);
  // Both meet the requested accuracy: 200 steps of local error <= tol give a global error
  // <= 200 tol (the oscillator neither grows nor damps errors).
  CHECK(e_with <= 200 * kTol);
  CHECK(e_without <= 200 * kTol);
}

TEST_CASE("integrators: stops inside a segment take the steps of separate segments, bit for bit", "[integrators]") {
  // The flight's thrust-curve breakpoints: 0.05 s apart over 10 s. Passed as `stops` to one
  // segment, every step must be the one that ending a segment at each stop and starting the
  // next with the derivative kept (FSAL) takes: the same end state to the bit, the same counts.
  // Stops at or before the start and at or after t_end change nothing.
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43, kFixedRk4);
  INFO(name(m));
  IntegratorOptions o = options(m, 0.02, 1e-6);
  o.initial_step_s = 1.0;
  NoWitness w;
  Recorder<2> rec;
  std::vector<double> stops{-1.0, 0.0};
  for (int i = 1; i < 200; ++i) stops.push_back(0.05 * i);
  stops.insert(stops.end(), {10.0, 11.0});

  ode::StepperState<2> separate;
  double t_separate = 0.0;
  ode::Vec<2> y_separate(1.0, 0.0);
  for (int i = 1; i <= 200; ++i) {
    REQUIRE(ode::integrate_segment<2, 0>(oscillator, w, rec, t_separate, y_separate, i < 200 ? stops[i + 1] : 10.0, o,
                                         control<2>(1e-6), separate).end == ode::SegmentEnd::ReachedEnd);
    separate.derivative_valid = true;
  }
  ode::StepperState<2> one;
  double t_one = 0.0;
  ode::Vec<2> y_one(1.0, 0.0);
  const auto next_stop = [&](double t, double t_limit) {
    const auto it = std::upper_bound(stops.begin(), stops.end(), t);
    return it != stops.end() && *it < t_limit ? *it : t_limit;
  };
  REQUIRE(ode::integrate_segment<2, 0>(oscillator, w, rec, t_one, y_one, 10.0, o, control<2>(1e-6), one, next_stop)
              .end == ode::SegmentEnd::ReachedEnd);
  CHECK(t_one == t_separate);
  CHECK(y_one[0] == y_separate[0]);
  CHECK(y_one[1] == y_separate[1]);
  CHECK(one.accepted_steps == separate.accepted_steps);
  CHECK(one.rhs_evaluations == separate.rhs_evaluations);
  CHECK(one.accepted_steps >= 200);  // at least one step per 0.05 s: no stop was stepped over

  // Paused after every step and resumed, the same segment takes the same steps, bit for bit.
  ode::StepperState<2> paused;
  double t_paused = 0.0;
  ode::Vec<2> y_paused(1.0, 0.0);
  int pauses = 0;
  for (;;) {
    const auto res = ode::integrate_segment<2, 0>(oscillator, w, rec, t_paused, y_paused, 10.0, o, control<2>(1e-6),
                                                  paused, next_stop, true);
    if (res.end != ode::SegmentEnd::Paused) break;
    ++pauses;
  }
  CHECK(pauses == one.accepted_steps - 1);  // after every step but the last, which reaches t_end
  CHECK(t_paused == t_one);
  CHECK(y_paused[0] == y_one[0]);
  CHECK(y_paused[1] == y_one[1]);
  CHECK(paused.rhs_evaluations == one.rhs_evaluations);
}

TEST_CASE("integrators: a forced step far inside tolerance does not keep RK4(3) off longer forced steps", "[integrators]") {
  // A 1 ms segment (an event just after another) then the 200 forced 0.05 s steps of the test
  // above. The 1 ms step's RK4(3) error is ~5e-3 h^4 = 5e-15, so its step factor is the clamped
  // maximum (5): that says only "longer steps pass too", not "at most 5 ms". Every one of the 201
  // steps must still be tried with RK4(3) (a bound of 5 ms would send all 200 to Dormand-Prince).
  constexpr double kTol = 1e-6;
  IntegratorOptions o = options(kDormandPrinceRk43, 0.0, kTol);
  o.initial_step_s = 1.0;
  NoWitness w;
  Recorder<2> rec;
  ode::StepperState<2> st;
  double t = 0.0;
  ode::Vec<2> y(1.0, 0.0);
  for (int i = 0; i <= 200; ++i) {
    const double t_end = i == 0 ? 1e-3 : 1e-3 + 0.05 * i;
    REQUIRE(ode::integrate_segment<2, 0>(oscillator, w, rec, t, y, t_end, o, control<2>(kTol), st).end ==
            ode::SegmentEnd::ReachedEnd);
    st.derivative_valid = true;  // continuous right-hand side at each segment end (FSAL)
  }
  CHECK(st.low_order_attempts == 201);
  CHECK(st.rejected_steps == 0);
  CHECK(st.rhs_evaluations == 1 + 4 * 201);
  CHECK(std::hypot(y[0] - std::cos(t), y[1] + std::sin(t)) <= 201 * kTol);
}

TEST_CASE("integrators: an adaptive step within the safety margin of a time event is stretched onto it", "[integrators]") {
  // y' = 1 has zero local error, so the first trial step (initial_step_s) is accepted as it is.
  // A trial of 0.95 s towards t_end = 1 s lies within kStretchToEventFraction (0.9) of the segment:
  // one step onto 1 s, not a 0.95 s step and a 0.05 s sliver. A trial of 0.85 s is not stretched.
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43);
  INFO(name(m));
  auto constant = [](double, const ode::Vec<1>&, ode::Vec<1>& dy) { dy[0] = 1.0; };
  const auto steps_for = [&](double first_step_s) {
    IntegratorOptions o = options(m, 0.0, 1e-8);
    o.initial_step_s = first_step_s;
    NoWitness w;
    Recorder<1> rec;
    ode::StepperState<1> st;
    double t = 0.0;
    ode::Vec<1> y(0.0);
    REQUIRE(ode::integrate_segment<1, 0>(constant, w, rec, t, y, 1.0, o, control<1>(1e-8), st).end ==
            ode::SegmentEnd::ReachedEnd);
    CHECK(t == 1.0);
    CHECK(y[0] == Approx(1.0).epsilon(1e-15));
    return st.accepted_steps;
  };
  STATIC_REQUIRE(ode::kStretchToEventFraction == 0.9);
  CHECK(steps_for(0.95) == 1);
  CHECK(steps_for(0.85) == 2);
}

TEST_CASE("integrators: the step controller's inverse root matches pow to 3e-6", "[integrators]") {
  // The controller's factor err^(-1/(q+1)) for q = 3 (RK4(3)) and 4 (Dormand-Prince), over
  // error norms 1e-30 .. 1e30, against std::pow; the promise is 3e-6 relative (three Newton steps
  // from a start within 8 %: 8 % -> 2e-2 -> 1.1e-3 -> 2.6e-6), exact at 1.
  double worst = 0.0;
  for (const int n : {4, 5}) {
    for (double x = 1e-30; x < 1e30; x *= 1.0137) {
      const double expected = std::pow(x, -1.0 / n);
      const double got = n == 4 ? theo::ode::inverse_root<4>(x) : theo::ode::inverse_root<5>(x);
      worst = std::max(worst, std::abs(got / expected - 1.0));
    }
  }
  INFO("worst relative deviation from pow: " << worst);
  CHECK(worst <= 3e-6);
  CHECK(worst > 1e-9);  // three steps, not five: the promise above is what is tested
  CHECK(theo::ode::inverse_root<5>(1.0) == 1.0);
  // The clamp: a tiny error grows the step by at most kMaxStepFactor, a huge one shrinks it by
  // kMinStepFactor; err = 1 gives the safety factor.
  CHECK(theo::ode::step_factor(1e-30, 4) == theo::ode::kMaxStepFactor);
  CHECK(theo::ode::step_factor(4.9e-320, 3) == theo::ode::kMaxStepFactor);  // subnormal
  CHECK(theo::ode::step_factor(1e30, 3) == theo::ode::kMinStepFactor);
  CHECK(theo::ode::step_factor(1.0, 4) == Approx(theo::ode::kSafetyFactor).epsilon(1e-15));
  // A rejected step's retry is shorter than kSafetyFactor = kStretchToEventFraction times it, so the
  // stretch never puts it back onto the event it failed on (ode.hpp): for every error norm just
  // above 1, where the root's error would matter, the factor stays below the safety factor.
  for (const int q : {3, 4}) {
    for (double excess = 1e-15; excess < 1.0; excess *= 1.37) {
      INFO("order " << q << ", error norm 1 + " << excess);
      CHECK(theo::ode::step_factor(1.0 + excess, q) < theo::ode::kStretchToEventFraction);
    }
  }
}

TEST_CASE("integrators: a stage burning down takes few rejected steps (predictive step control)", "[integrators]") {
  // v' = T/m, m' = -mdot from m0 = 1 to 0.001 m0 (T = 3, mdot = 1): v = (T/mdot) ln(m0/m) in closed
  // form. The error constant of a step grows like m^-6 (the 5th derivative of 1/m) as the stage
  // burns down, by more than the 1/0.9^5 = 1.69 the safety factor allows once a step burns 9 % of
  // what is left, so a controller that takes it for constant proposes steps that fail: the plain
  // factor was rejected on 18 of 40 attempts here (17 of 38 with RK4(3) forced steps).
  // Gustafsson's predictive factor extrapolates the trend: 1 rejection.
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43);
  INFO(name(m));
  constexpr double kThrust = 3.0, kFlow = 1.0, kEnd = 0.999, kTol = 1e-6;
  const auto stage = [&](double, const ode::Vec<2>& y, ode::Vec<2>& dydt) {
    dydt[0] = kThrust / y[1];
    dydt[1] = -kFlow;
  };
  const IntegratorOptions o = options(m, 0.0, kTol);
  ode::StepperState<2> st;
  const ode::Vec<2> y = run<2>(stage, ode::Vec<2>(0.0, 1.0), kEnd, o, kTol, &st);
  INFO("accepted " << st.accepted_steps << ", rejected " << st.rejected_steps);
  CHECK(y[1] == Approx(1.0 - kEnd).epsilon(1e-9));
  // Global error <= steps x the local allowance atol + rtol |v| (v' does not depend on v: no
  // amplification), |v| <= 21.
  const double v_exact = kThrust / kFlow * std::log(1.0 / (1.0 - kEnd));
  CHECK(std::abs(y[0] - v_exact) <= st.accepted_steps * kTol * (1.0 + v_exact));
  CHECK(st.rejected_steps <= 2);
}

TEST_CASE("integrators: a state event inside a step whose right-hand side is projected gets its state from a step of its own",
          "[integrators]") {
  // y' = 1 + K s (1 - s) (2 s - 1) with s = (t - t0) / h over the step being taken: the bump
  // integrates to zero over every step, so y = t at each step's end whatever the steps, but inside
  // a step y leaves t by up to K h / 96 (a right-hand side that, like BoosterStepCurve, replaces a
  // kink by a projection whose solution is exact at the step's ends only). The witness t - 0.5
  // fires inside a step; the state there must be y = 0.5, not the dense output's.
  const auto m = GENERATE(kDormandPrince, kDormandPrinceRk43, kFixedRk4);
  const bool projected = GENERATE(true, false);
  INFO(name(m) << (projected ? ", projected (begin_step answers false)" : ", declared exact inside"));
  struct BumpRhs {
    bool projected;
    double t0 = 0.0, h = 1.0;
    void operator()(double t, const ode::Vec<1>&, ode::Vec<1>& dy) const {
      constexpr double kBump = 10.0;
      const double s = (t - t0) / h;
      dy[0] = 1.0 + kBump * s * (1.0 - s) * (2.0 * s - 1.0);
    }
    bool begin_step(double t0_s, double h_s) {
      t0 = t0_s;
      h = h_s;
      return !projected;
    }
  } f{projected};
  auto witness = [](double t, const ode::Vec<1>&, std::array<double, 1>& g) { g[0] = 0.5 - t; };
  Recorder<1> rec;
  ode::StepperState<1> st;
  IntegratorOptions o = options(m, 0.3, 1e-10);
  o.initial_step_s = 0.3;
  o.max_step_s = 0.3;
  double t = 0.0;
  ode::Vec<1> y(0.0);
  REQUIRE(ode::integrate_segment<1, 1>(f, witness, rec, t, y, 2.0, o, control<1>(1e-10), st).end ==
          ode::SegmentEnd::StateEvent);
  CHECK(t == Approx(0.5).epsilon(1e-9));
  REQUIRE(rec.steps.back().t_end < rec.steps.back().t0 + rec.steps.back().h);  // inside the step
  if (projected) {
    CHECK(y[0] == Approx(t).epsilon(1e-12));  // the bump over [t0, t_event] integrates to zero too
  } else if (m.method == IntegratorMethod::DormandPrince45) {
    // The continuous extension, built from the stages, carries the bump's partial integral (RK4's
    // cubic Hermite on the end values and slopes does not see it).
    CHECK(std::abs(y[0] - t) > 1e-4);
  }
}
