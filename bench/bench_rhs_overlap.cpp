/// How much of one right-hand-side evaluation is waiting (issue 10, the last lever: evaluating
/// several cases of a sweep side by side). Usage: bench_rhs_overlap [STUDY.toml] [seconds]
///
/// Flies the study's flight once with a 1 s history and takes its states (r, v, mass, and the
/// mode the time implies) as the inputs. Then times FlightDynamics::evaluate + derivative over
/// them three ways, on one core:
///  - chained: each evaluation's input depends on the one before's output (an added
///    0 * dy/dt, 0 read from a volatile so the compiler cannot drop it), as the stages of one
///    Runge–Kutta step depend on each other: the latency of one evaluation;
///  - two chains interleaved: two such chains advanced alternately, so the core can overlap one
///    chain's evaluation with the other's (what two cases flown side by side could get without SIMD);
///  - independent: no dependency between evaluations (the throughput bound).
/// If chained ≈ independent, the core is already busy during an evaluation and running cases side
/// by side cannot make one evaluation cheaper in time; only fewer instructions can (SIMD lanes).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/flight/flight.hpp"
#include "engine/flight/flight_dynamics.hpp"
#include "engine/flight/flight_history.hpp"
#include "io/study/study.hpp"

namespace {

struct Input {
  double t_s;
  theo::FlightStateVector y;
  theo::FlightMode mode;
};

/// The flight's states at its history's sample times, each with the mode the time implies
/// (gravity turn: the attitude law does not change the cost much; boosters and stages by the
/// result's separation times).
std::vector<Input> inputs_from(const theo::FlightConfig& cfg) {
  theo::FlightHistory history;
  history.interval_s = 1.0;
  const theo::FlightResult r = theo::fly(cfg, &history);
  std::vector<Input> out;
  for (const theo::FlightSample& s : history.samples) {
    if (!(s.phase >= 1.0)) continue;  // on the pad
    Input in;
    in.t_s = s.time_s;
    in.y = theo::FlightStateVector::Zero();
    in.y.segment<3>(theo::idx::r) << s.x_m, s.y_m, s.z_m;
    in.y.segment<3>(theo::idx::v) << s.vx_m_s, s.vy_m_s, s.vz_m_s;
    in.y[theo::idx::mass] = s.mass_kg;
    in.mode.lifted_off = true;
    in.mode.attitude = s.phase >= 3.0 ? theo::Attitude::GravityTurn : theo::Attitude::Vertical;
    in.mode.pitch_in_launch_plane = false;
    in.mode.boosters_attached = !(s.time_s >= r.booster_separation_s);
    in.mode.stage1_burning = !(s.time_s >= r.stage_separation_s);
    in.mode.stage2_burning = s.thrust_n > 0 && !in.mode.stage1_burning;
    in.mode.shroud_attached = false;
    out.push_back(in);
  }
  return out;
}

volatile double g_zero = 0.0;  ///< read at run time, so 0 * x stays in the dependency chain

constexpr int kRounds = 7;  ///< alternating rounds of the three timings

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string study_file = argc > 1 ? argv[1] : "studies/sweeps/table_2_4_validation.toml";
  const double seconds = argc > 2 ? std::stod(argv[2]) : 2.0;
  const theo::Study study = theo::load_study(study_file);
  const std::vector<Input> in = inputs_from(study.flight);
  const theo::FlightDynamics dyn(study.flight);
  const std::size_t n = in.size();
  std::printf("%zu states of %s\n", n, study_file.c_str());

  const auto time_per_evaluation_ns = [&](auto&& sweep_once, int evaluations_per_sweep) {
    long sweeps = 0;
    const auto t0 = std::chrono::steady_clock::now();
    double elapsed = 0.0;
    while (elapsed < seconds) {
      sweep_once();
      ++sweeps;
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return elapsed * 1e9 / (static_cast<double>(sweeps) * evaluations_per_sweep);
  };

  double sink = 0.0;
  const auto chained = [&] {
    theo::FlightCursors cur;
    theo::FlightPoint p;
    theo::FlightStateVector dydt = theo::FlightStateVector::Zero(), y;
    const double zero = g_zero;
    for (std::size_t i = 0; i < n; ++i) {
      y = in[i].y + zero * dydt;
      dyn.evaluate(in[i].t_s, y, in[i].mode, cur, p);
      dyn.derivative(p, in[i].mode, dydt);
    }
    sink += dydt.sum();
  };
  const auto two_chains = [&] {
    theo::FlightCursors cur_a, cur_b;
    theo::FlightPoint pa, pb;
    theo::FlightStateVector da = theo::FlightStateVector::Zero(), db = da, ya, yb;
    const double zero = g_zero;
    const std::size_t half = n / 2;
    for (std::size_t i = 0; i < half; ++i) {
      const Input& a = in[i];
      const Input& b = in[half + i];
      ya = a.y + zero * da;
      yb = b.y + zero * db;
      dyn.evaluate(a.t_s, ya, a.mode, cur_a, pa);
      dyn.derivative(pa, a.mode, da);
      dyn.evaluate(b.t_s, yb, b.mode, cur_b, pb);
      dyn.derivative(pb, b.mode, db);
    }
    sink += da.sum() + db.sum();
  };
  const auto independent = [&] {
    theo::FlightCursors cur;
    theo::FlightPoint p;
    theo::FlightStateVector dydt, sum = theo::FlightStateVector::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      dyn.evaluate(in[i].t_s, in[i].y, in[i].mode, cur, p);
      dyn.derivative(p, in[i].mode, dydt);
      sum += dydt;
    }
    sink += sum.sum();
  };

  // Alternating rounds, the medians of their ratios: this VM's speed drifts by 10-30 % within
  // a minute, so only ratios measured side by side mean anything.
  const int n_eval = static_cast<int>(n), n_pairs = static_cast<int>(2 * (n / 2));
  std::vector<double> interleaved_ratio, independent_ratio;
  for (int round = 0; round < kRounds; ++round) {
    const double c = time_per_evaluation_ns(chained, n_eval);
    const double t = time_per_evaluation_ns(two_chains, n_pairs);
    const double i = time_per_evaluation_ns(independent, n_eval);
    std::printf("round %d: ns per evaluate+derivative: chained %.1f, two chains interleaved %.1f, "
                "independent %.1f\n",
                round, c, t, i);
    interleaved_ratio.push_back(t / c);
    independent_ratio.push_back(i / c);
  }
  std::printf("medians over %d rounds, relative to chained: two chains interleaved %.3f, independent %.3f\n",
              kRounds, median(interleaved_ratio), median(independent_ratio));
  std::printf("(sink %g)\n", sink);
  return 0;
}
