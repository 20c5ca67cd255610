/// Accuracy and cost on a random sample of a sweep's cases (issue 10).
/// Usage: bench_accuracy STUDY.toml [CASES] [SEED] [--set key=value ...] [--no-reference]
/// Draws CASES distinct case indices (default 200) of the study's [sweep] grid with a seeded
/// generator (default seed 1), flies each with the study's integrator settings and against the
/// converged reference (IntegratorOptions::converged_reference: Dormand-Prince, rtol 1e-12, max step 0.25 s),
/// and prints the worst burnout errors in units of the accuracy goal (20 m, 0.38 m/s, 0.005 deg:
/// 1 % of the thesis's success band) with the case that has them, the status agreement, and RHS
/// evaluations and accepted steps per trajectory; worst errors over all burnouts and over those
/// above 100 km (the falling-back cases below are ill-conditioned, see kSensibleAtmosphereTop_m);
/// --per-case prints each burnout. With --no-reference only the study setting is
/// flown (for `valgrind --tool=callgrind --toggle-collect='theo::fly*'`: instructions per
/// trajectory = collected instructions / CASES).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "engine/core/units.hpp"
#include "engine/flight/flight.hpp"
#include "io/study/study.hpp"
#include "io/study/sweep_spec.hpp"

namespace {

/// The accuracy goal: 1 % of the thesis's success band (altitude, speed, flight-path angle).
constexpr double kGoalAltitude_m = 20.0, kGoalSpeed_m_s = 0.38, kGoalFpa_deg = 0.005;

/// Burnout above this altitude [m] is out of the sensible atmosphere (q < 20 Pa at orbital speed).
/// Below it a falling-back vehicle burns out at Mach 15-20 under q ~ 1-2 MPa, where drag makes the
/// burnout state ill-conditioned: such cases are reported apart (they are Fail at any tolerance).
constexpr double kSensibleAtmosphereTop_m = 100000.0;

struct Worst {
  double value = 0.0;
  std::uint64_t case_index = 0;
  void add(double v, std::uint64_t c) {
    if (v > value) value = v, case_index = c;
  }
};

/// Worst burnout errors of a set of cases, in units of the accuracy goal.
struct WorstErrors {
  Worst dh, dv, dg;
  long long cases = 0;
  void add(double eh, double ev, double eg, std::uint64_t c) {
    dh.add(eh, c), dv.add(ev, c), dg.add(eg, c), ++cases;
  }
  bool met() const { return dh.value <= 1 && dv.value <= 1 && dg.value <= 1; }
  void print(const char* label) const {
    std::printf("%s (%lld cases): worst dh/20m %.4f (case %llu), dv/0.38 %.4f (case %llu), dfpa/.005 %.4f (case %llu): %s\n",
                label, cases, dh.value, static_cast<unsigned long long>(dh.case_index), dv.value,
                static_cast<unsigned long long>(dv.case_index), dg.value,
                static_cast<unsigned long long>(dg.case_index), met() ? "met" : "MISSED");
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> positional, sets;
  bool with_reference = true, per_case = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-reference") == 0) {
      with_reference = false;
    } else if (std::strcmp(argv[i], "--per-case") == 0) {
      per_case = true;
    } else if (std::strcmp(argv[i], "--set") == 0 && i + 1 < argc) {
      sets.push_back(argv[++i]);
    } else {
      positional.push_back(argv[i]);
    }
  }
  if (positional.empty()) {
    std::fprintf(stderr, "usage: bench_accuracy STUDY.toml [CASES] [SEED] [--set k=v ...] [--no-reference]\n");
    return 2;
  }
  const std::size_t cases = positional.size() > 1 ? std::stoul(positional[1]) : 200;
  const std::uint64_t seed = positional.size() > 2 ? std::stoull(positional[2]) : 1;
  const theo::Study study = theo::load_study(positional[0], sets);
  const theo::SweepSpec spec = theo::read_sweep_spec(study);
  const std::uint64_t grid_cases = spec.grid().case_count();

  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::uint64_t> pick(0, grid_cases - 1);
  std::set<std::uint64_t> chosen;
  while (chosen.size() < std::min<std::uint64_t>(cases, grid_cases)) chosen.insert(pick(rng));

  WorstErrors all, above_atmosphere;
  long long evaluations = 0, steps = 0, status_mismatch = 0, class_mismatch = 0, burnouts = 0;
  for (std::uint64_t c : chosen) {
    theo::FlightConfig cfg = spec.space.case_config(study.flight, c);
    const theo::FlightResult r = theo::fly(cfg);
    evaluations += r.rhs_evaluations;
    steps += r.steps;
    if (r.status == theo::FlightStatus::Burnout) ++burnouts;
    if (!with_reference) continue;
    cfg.integrator = cfg.integrator.converged_reference();
    const theo::FlightResult ref = theo::fly(cfg);
    if (ref.status != r.status) {
      ++status_mismatch;
      std::printf("case %llu: status %s, reference %s\n", static_cast<unsigned long long>(c),
                  std::string(theo::to_string(r.status)).c_str(), std::string(theo::to_string(ref.status)).c_str());
      continue;
    }
    if (ref.target_class != r.target_class) ++class_mismatch;
    if (ref.status != theo::FlightStatus::Burnout) continue;
    const double eh = std::abs(r.altitude_m - ref.altitude_m) / kGoalAltitude_m;
    const double ev = std::abs(r.inertial_speed_m_s - ref.inertial_speed_m_s) / kGoalSpeed_m_s;
    const double eg = std::abs(r.inertial_fpa_rad - ref.inertial_fpa_rad) * theo::units::kDegPerRad / kGoalFpa_deg;
    if (per_case) {
      std::printf("case %llu burnout h %.0f m fpa %.3f deg v %.1f m/s: dh %.4f dv %.4f dfpa %.4f, %ld evaluations\n",
                  static_cast<unsigned long long>(c), r.altitude_m, r.inertial_fpa_rad * theo::units::kDegPerRad,
                  r.inertial_speed_m_s, eh, ev, eg, r.rhs_evaluations);
    }
    all.add(eh, ev, eg, c);
    if (ref.altitude_m >= kSensibleAtmosphereTop_m) above_atmosphere.add(eh, ev, eg, c);
  }
  const double n = static_cast<double>(chosen.size());
  std::printf("study %s: %zu of %llu cases (seed %llu), %lld burnout\n", positional[0].c_str(),
              chosen.size(), static_cast<unsigned long long>(grid_cases),
              static_cast<unsigned long long>(seed), burnouts);
  std::printf("rhs evaluations / traj %.1f, accepted steps / traj %.1f\n", evaluations / n, steps / n);
  if (!with_reference) return 0;
  std::printf("status differs: %lld, target class differs: %lld\n", status_mismatch, class_mismatch);
  all.print("all burnouts");
  above_atmosphere.print("burnout above 100 km");
  return 0;
}
