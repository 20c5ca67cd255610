#include "engine/optimize/nlp_solver.hpp"

namespace theo {

const char* to_string(NlpTermination t) {
  switch (t) {
    case NlpTermination::Converged: return "converged";
    case NlpTermination::Infeasible: return "infeasible";
    case NlpTermination::EvaluationLimit: return "evaluation_limit";
    case NlpTermination::SeedUndefined: return "seed_undefined";
    case NlpTermination::Failure: return "failure";
    case NlpTermination::Interrupted: return "interrupted";
    case NlpTermination::Searched: return "searched";
  }
  return "failure";
}

// The method files (one per algorithm).
std::unique_ptr<NlpSolver> make_slsqp_solver(const NlpOptions& options);
std::unique_ptr<NlpSolver> make_auglag_solver(const NlpOptions& options);

std::unique_ptr<NlpSolver> make_nlp_solver(const NlpOptions& options) {
  options.validate();
  if (options.algorithm == "auglag") return make_auglag_solver(options);
  return make_slsqp_solver(options);
}

}  // namespace theo
