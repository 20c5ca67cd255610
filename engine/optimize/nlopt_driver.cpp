#include "engine/optimize/nlopt_driver.hpp"

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace theo {

namespace {

/// A point as the method sees it: values (with the undefined-point recovery applied) and, if
/// asked for, their unit-box gradients.
struct ScaledPoint {
  std::vector<double> u;
  NlpValues values;
  bool has_gradient = false;
  std::vector<double> objective_gradient;
  std::vector<std::vector<double>> equality_gradient, inequality_gradient;  ///< [constraint][coordinate]
};

/// Thrown inside a callback when the evaluation budget is spent or NlpOptions::stop is raised
/// (NLopt turns either into a forced stop).
struct BudgetSpent : nlopt::forced_stop {};
struct StopRaised : nlopt::forced_stop {};

/// Points kept for reuse: NLopt asks for the objective and each constraint group separately at
/// the same point.
constexpr std::size_t kCachedPoints = 4;

class Driver {
 public:
  /// `seed`: the starting point (x units), reported as the best point if the solve is
  /// interrupted before its first evaluation.
  Driver(const NlpProblem& p, const NlpOptions& o, std::vector<double> seed)
      : problem_(p), options_(o), n_(p.lower.size()), seed_(std::move(seed)) {}

  const ScaledPoint& point(const double* u_in, bool need_gradient) {
    std::vector<double> u(u_in, u_in + n_);
    for (auto& c : cache_) {
      if (c.u == u && (c.has_gradient || !need_gradient)) return c;
    }
    if (options_.stop && options_.stop->load()) {
      interrupted_ = true;
      throw StopRaised();
    }
    const std::size_t needed = need_gradient ? n_ + 1 : 1;
    if (summary_.evaluations + needed > options_.max_evaluations) {
      budget_spent_ = true;
      throw BudgetSpent();
    }
    ScaledPoint p;
    p.u = u;
    const std::size_t iteration = summary_.history.size();
    p.values = record(iteration, false, u, evaluate(u));
    summary_.history.push_back({x_of(u), p.values.objective,
                                constraint_violation(p.values, problem_.equality_tolerance,
                                                     options_.inequality_tolerance),
                                p.values.defined});
    if (p.values.defined) last_defined_objective_ = p.values.objective;
    if (need_gradient) differentiate(p, iteration);
    recover_undefined(p.values);
    cache_.push_front(std::move(p));
    if (cache_.size() > kCachedPoints) cache_.pop_back();
    return cache_.front();
  }

  NlpSummary finish(NlpTermination termination, std::string message) {
    summary_.termination = termination;
    summary_.message = std::move(message);
    choose_best();
    if (summary_.termination == NlpTermination::Converged && !summary_.feasible) {
      summary_.termination = NlpTermination::Infeasible;
    }
    return std::move(summary_);
  }

  bool budget_spent() const { return budget_spent_; }
  bool interrupted() const { return interrupted_; }
  std::size_t equality_count() const { return problem_.equality_count; }
  std::size_t inequality_count() const { return problem_.inequality_count; }

 private:
  std::vector<double> x_of(const std::vector<double>& u) const {
    std::vector<double> x(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      x[i] = problem_.lower[i] + std::clamp(u[i], 0.0, 1.0) * (problem_.upper[i] - problem_.lower[i]);
    }
    return x;
  }
  NlpValues evaluate(const std::vector<double>& u) const { return defined_only(problem_.evaluate(x_of(u))); }
  /// A point whose objective is not finite is undefined too.
  static NlpValues defined_only(NlpValues v) {
    if (v.defined && !std::isfinite(v.objective)) v.defined = false;
    return v;
  }
  const NlpValues& record(std::size_t iteration, bool gradient, const std::vector<double>& u, NlpValues v) {
    summary_.evaluated.push_back({iteration, gradient, x_of(u), std::move(v)});
    ++summary_.evaluations;
    return summary_.evaluated.back().values;
  }

  /// Forward differences in parallel; undefined neighbours retried on the other side.
  void differentiate(ScaledPoint& p, std::size_t iteration) {
    const double h = options_.gradient_step;
    std::vector<double> step(n_);
    for (std::size_t i = 0; i < n_; ++i) step[i] = p.u[i] + h <= 1.0 ? h : -h;
    std::vector<NlpValues> side = neighbours(p.u, step);
    std::vector<std::size_t> retry;
    for (std::size_t i = 0; i < n_; ++i) {
      record(iteration, true, shifted(p.u, i, step[i]), side[i]);
      if (!side[i].defined) retry.push_back(i);
    }
    if (!retry.empty()) {
      std::vector<double> other(n_, 0.0);
      for (std::size_t i : retry) other[i] = -step[i];
      std::vector<NlpValues> back = neighbours(p.u, other, retry);
      for (std::size_t i : retry) {
        if (summary_.evaluations >= options_.max_evaluations) break;
        record(iteration, true, shifted(p.u, i, other[i]), back[i]);
        side[i] = back[i];
        step[i] = other[i];
      }
    }
    const std::size_t me = problem_.equality_count, mi = problem_.inequality_count;
    p.has_gradient = true;
    p.objective_gradient.assign(n_, 0.0);
    p.equality_gradient.assign(me, std::vector<double>(n_, 0.0));
    p.inequality_gradient.assign(mi, std::vector<double>(n_, 0.0));
    if (!p.values.defined) return;  // recovery: zero gradient at an undefined point
    for (std::size_t i = 0; i < n_; ++i) {
      if (!side[i].defined) continue;
      p.objective_gradient[i] = (side[i].objective - p.values.objective) / step[i];
      for (std::size_t k = 0; k < me; ++k) p.equality_gradient[k][i] = (side[i].equality[k] - p.values.equality[k]) / step[i];
      for (std::size_t k = 0; k < mi; ++k) {
        p.inequality_gradient[k][i] = (side[i].inequality[k] - p.values.inequality[k]) / step[i];
      }
    }
  }
  static std::vector<double> shifted(std::vector<double> u, std::size_t i, double d) {
    u[i] += d;
    return u;
  }
  /// Values at u + step[i] e_i for every i of `which` (all when empty): one batch
  /// (NlpProblem::evaluate_batch), else `evaluate` in parallel.
  std::vector<NlpValues> neighbours(const std::vector<double>& u, const std::vector<double>& step,
                                    const std::vector<std::size_t>& which = {}) const {
    std::vector<std::size_t> idx = which;
    if (idx.empty()) {
      for (std::size_t i = 0; i < n_; ++i) idx.push_back(i);
    }
    std::vector<NlpValues> out(n_);
    if (problem_.evaluate_batch) {
      std::vector<std::vector<double>> xs;
      for (std::size_t i : idx) xs.push_back(x_of(shifted(u, i, step[i])));
      std::vector<NlpValues> values = problem_.evaluate_batch(xs);
      for (std::size_t k = 0; k < idx.size(); ++k) out[idx[k]] = defined_only(std::move(values.at(k)));
      return out;
    }
    oneapi::tbb::parallel_for(std::size_t{0}, idx.size(), [&](std::size_t k) {
      out[idx[k]] = evaluate(shifted(u, idx[k], step[idx[k]]));
    });
    return out;
  }

  void recover_undefined(NlpValues& v) const {
    if (v.defined) return;
    v.objective = last_defined_objective_ + kUndefinedPenalty;
    v.equality.assign(problem_.equality_count, kUndefinedPenalty);
    v.inequality.assign(problem_.inequality_count, kUndefinedPenalty);
  }

  /// Lightest feasible iterate, else the one with the smallest violation (then objective).
  void choose_best() {
    const NlpEvaluation* best = nullptr;
    double best_violation = 0.0;
    for (const NlpEvaluation& e : summary_.evaluated) {
      if (e.gradient || !e.values.defined) continue;
      const double v = constraint_violation(e.values, problem_.equality_tolerance, options_.inequality_tolerance);
      const bool feasible = v <= 0.0;
      const bool better = !best || (feasible && best_violation > 0.0) ||
                          (feasible == (best_violation <= 0.0) &&
                           (feasible ? e.values.objective < best->values.objective
                                     : v < best_violation));
      if (better) {
        best = &e;
        best_violation = v;
      }
    }
    if (!best) {
      if (summary_.termination != NlpTermination::Interrupted) summary_.termination = NlpTermination::SeedUndefined;
      summary_.values.defined = false;
      summary_.x = seed_;
      if (!summary_.evaluated.empty()) {
        summary_.x = summary_.evaluated.front().x;
        summary_.values = summary_.evaluated.front().values;
      }
      summary_.violation = std::numeric_limits<double>::infinity();
      return;
    }
    summary_.x = best->x;
    summary_.values = best->values;
    summary_.violation = std::max(best_violation, 0.0);
    summary_.feasible = best_violation <= 0.0;
  }

  const NlpProblem& problem_;
  const NlpOptions& options_;
  std::size_t n_;
  std::deque<ScaledPoint> cache_;
  NlpSummary summary_;
  std::vector<double> seed_;
  double last_defined_objective_ = 0.0;
  bool budget_spent_ = false, interrupted_ = false;
};

double objective_callback(unsigned, const double* u, double* grad, void* data) {
  auto& d = *static_cast<Driver*>(data);
  const ScaledPoint& p = d.point(u, grad != nullptr);
  if (grad) std::copy(p.objective_gradient.begin(), p.objective_gradient.end(), grad);
  return p.values.objective;
}

template <bool Equality>
void constraint_callback(unsigned m, double* result, unsigned n, const double* u, double* grad, void* data) {
  auto& d = *static_cast<Driver*>(data);
  const ScaledPoint& p = d.point(u, grad != nullptr);
  const auto& values = Equality ? p.values.equality : p.values.inequality;
  const auto& gradient = Equality ? p.equality_gradient : p.inequality_gradient;
  for (unsigned k = 0; k < m; ++k) {
    result[k] = values[k];
    if (grad) std::copy(gradient[k].begin(), gradient[k].end(), grad + std::size_t(k) * n);
  }
}

const char* nlopt_result_text(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "objective stop value reached";
    case nlopt::FTOL_REACHED: return "objective change below tolerance";
    case nlopt::XTOL_REACHED: return "step below x_tolerance";
    case nlopt::MAXEVAL_REACHED: return "NLopt evaluation limit reached";
    case nlopt::MAXTIME_REACHED: return "time limit reached";
    default: return "stopped";
  }
}

}  // namespace

NlpSummary solve_with_nlopt(nlopt::opt& opt, const NlpProblem& problem, const NlpOptions& options,
                            const std::vector<double>& x0) {
  const std::size_t n = problem.lower.size();
  std::vector<double> seed(n);
  for (std::size_t i = 0; i < n; ++i) seed[i] = std::clamp(x0[i], problem.lower[i], problem.upper[i]);
  Driver driver(problem, options, seed);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_xtol_abs(options.x_tolerance);
  opt.set_min_objective(objective_callback, &driver);
  if (problem.equality_count > 0) {
    opt.add_equality_mconstraint(constraint_callback<true>, &driver,
                                 std::vector<double>(problem.equality_count, problem.equality_tolerance));
  }
  if (problem.inequality_count > 0) {
    opt.add_inequality_mconstraint(constraint_callback<false>, &driver,
                                   std::vector<double>(problem.inequality_count, options.inequality_tolerance));
  }
  std::vector<double> u(n);
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = std::clamp((x0[i] - problem.lower[i]) / (problem.upper[i] - problem.lower[i]), 0.0, 1.0);
  }
  double f = 0.0;
  try {
    const nlopt::result r = opt.optimize(u, f);
    return driver.finish(NlpTermination::Converged, nlopt_result_text(r));
  } catch (const nlopt::roundoff_limited&) {
    return driver.finish(NlpTermination::Failure, "roundoff limited: no further progress possible");
  } catch (const nlopt::forced_stop&) {
    if (driver.interrupted()) return driver.finish(NlpTermination::Interrupted, "interrupted (SIGINT or SIGTERM)");
    if (driver.budget_spent()) {
      return driver.finish(NlpTermination::EvaluationLimit,
                           "max_evaluations = " + std::to_string(options.max_evaluations) + " spent");
    }
    return driver.finish(NlpTermination::Failure, "forced stop");
  } catch (const std::exception& e) {
    return driver.finish(NlpTermination::Failure, std::string("NLopt: ") + e.what());
  }
}

}  // namespace theo
