/// Single-trajectory throughput on one core (issue: trajectory engine, benchmark).
/// Usage: bench_fly [STUDY.toml] [seconds-per-setting]
/// Flies the study repeatedly with each integrator setting, in the same run: the converged
/// reference (IntegratorOptions::converged_reference: DP45, rtol 1e-12, max step 0.25 s), adaptive
/// DP45 at several tolerances, and fixed-step RK4 at 0.1 s (thesis §5.2). Prints trajectories/s, RHS evaluations per trajectory
/// and the burnout error against the reference in units of the accuracy goal
/// (20 m, 0.38 m/s, 0.005 deg: 1 % of the thesis's success band at 400 km).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/flight/flight.hpp"
#include "engine/core/units.hpp"
#include "io/study/study.hpp"

namespace {

struct Setting {
  std::string label;
  theo::IntegratorOptions options;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string study_file = argc > 1 ? argv[1] : "studies/validation/validation.toml";
  const double seconds = argc > 2 ? std::stod(argv[2]) : 2.0;
  const theo::Study study = theo::load_study(study_file);

  theo::FlightConfig reference_cfg = study.flight;
  reference_cfg.integrator = reference_cfg.integrator.converged_reference();
  const theo::FlightResult ref = theo::fly(reference_cfg);

  std::vector<Setting> settings;
  for (double tol : {1e-6, 1e-7, 1e-8, 1e-9, 1e-10}) {
    theo::IntegratorOptions o = study.flight.integrator;
    o.method = theo::IntegratorMethod::DormandPrince45;
    o.relative_tolerance = tol;
    char label[64];
    std::snprintf(label, sizeof label, "adaptive DP45 rtol %.0e", tol);
    settings.push_back({label, o});
  }
  theo::IntegratorOptions rk4 = study.flight.integrator;
  rk4.method = theo::IntegratorMethod::FixedRk4;
  rk4.fixed_step_s = 0.1;
  settings.push_back({"fixed RK4 dt 0.1 s", rk4});

  std::printf("study %s: reference burnout h = %.3f m, v = %.4f m/s, fpa = %.6f deg\n",
              study_file.c_str(), ref.altitude_m, ref.inertial_speed_m_s,
              ref.inertial_fpa_rad * theo::units::kDegPerRad);
  std::printf("%-26s %12s %10s %10s %10s %10s %8s\n", "setting", "traj/s", "rhs/traj", "dh/20m",
              "dv/0.38", "dfpa/.005", "goal");
  for (const Setting& s : settings) {
    theo::FlightConfig cfg = study.flight;
    cfg.integrator = s.options;
    theo::FlightResult r;
    long n = 0;
    const auto t0 = std::chrono::steady_clock::now();
    double elapsed = 0;
    while (elapsed < seconds) {
      r = theo::fly(cfg);
      ++n;
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    const double eh = std::abs(r.altitude_m - ref.altitude_m) / 20.0;
    const double ev = std::abs(r.inertial_speed_m_s - ref.inertial_speed_m_s) / 0.38;
    const double eg = std::abs(r.inertial_fpa_rad - ref.inertial_fpa_rad) * theo::units::kDegPerRad / 0.005;
    std::printf("%-26s %12.0f %10lld %10.4f %10.4f %10.4f %8s\n", s.label.c_str(), n / elapsed,
                static_cast<long long>(r.rhs_evaluations), eh, ev, eg,
                (eh <= 1 && ev <= 1 && eg <= 1) ? "met" : "MISSED");
  }
  return 0;
}
