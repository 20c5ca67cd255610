/// Augmented Lagrangian (Birgin & Martinez; NLopt AUGLAG) with bound-constrained MMA subproblems
/// (Svanberg's method of moving asymptotes, NLopt LD_MMA): every constraint becomes a penalty
/// with multiplier estimates. Slower than SLSQP on small problems, but it needs no consistent
/// linearization of the constraints. (L-BFGS subproblems stopped with NLopt's generic failure on
/// the staging test problem, whose forward-difference gradients are not exact.)
#include "engine/optimize/nlopt_driver.hpp"

namespace theo {

namespace {

/// Subproblem stopping: a fraction of the outer tolerance, so the outer loop decides.
constexpr double kSubproblemToleranceFactor = 0.1;

class AuglagSolver final : public NlpSolver {
 public:
  explicit AuglagSolver(NlpOptions options) : options_(std::move(options)) {}
  NlpSummary solve(const NlpProblem& problem, const std::vector<double>& x0) const override {
    const auto n = static_cast<unsigned>(problem.lower.size());
    nlopt::opt opt(nlopt::AUGLAG, n);
    nlopt::opt local(nlopt::LD_MMA, n);
    local.set_xtol_abs(options_.x_tolerance * kSubproblemToleranceFactor);
    opt.set_local_optimizer(local);
    return solve_with_nlopt(opt, problem, options_, x0);
  }

 private:
  NlpOptions options_;
};

}  // namespace

std::unique_ptr<NlpSolver> make_auglag_solver(const NlpOptions& options) {
  return std::make_unique<AuglagSolver>(options);
}

}  // namespace theo
