/// SLSQP (Kraft 1988, NLopt LD_SLSQP): a quasi-Newton SQP method that takes the equality and
/// inequality constraints directly; the default, because a design's targets are equalities.
#include "engine/optimize/nlopt_driver.hpp"

namespace theo {

namespace {

class SlsqpSolver final : public NlpSolver {
 public:
  explicit SlsqpSolver(NlpOptions options) : options_(std::move(options)) {}
  NlpSummary solve(const NlpProblem& problem, const std::vector<double>& x0) const override {
    nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(problem.lower.size()));
    return solve_with_nlopt(opt, problem, options_, x0);
  }

 private:
  NlpOptions options_;
};

}  // namespace

std::unique_ptr<NlpSolver> make_slsqp_solver(const NlpOptions& options) {
  return std::make_unique<SlsqpSolver>(options);
}

}  // namespace theo
