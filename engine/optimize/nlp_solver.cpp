#include "engine/optimize/nlp_solver.hpp"

#include <cmath>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"

namespace theo {

// The method files (one per algorithm).
std::unique_ptr<NlpSolver> make_slsqp_solver(const NlpOptions& options);
std::unique_ptr<NlpSolver> make_auglag_solver(const NlpOptions& options);

std::vector<std::string> nlp_algorithms() { return {"slsqp", "auglag"}; }

void NlpOptions::validate() const {
  const auto fail = [](const std::string& field, const std::string& value, const std::string& why) {
    throw ConfigError(field + " = " + value + ": " + why);
  };
  bool known = false;
  std::string list;
  for (const auto& a : nlp_algorithms()) {
    known = known || a == algorithm;
    list += (list.empty() ? "" : ", ") + a;
  }
  if (!known) fail("algorithm", "\"" + algorithm + "\"", "expected one of " + list);
  if (max_evaluations < 1) fail("max_evaluations", std::to_string(max_evaluations), "must be >= 1");
  const auto positive = [&](const char* field, double v, double hi) {
    if (!(v > 0 && v < hi)) fail(field, number_text(v), "must be in (0, " + number_text(hi) + ")");
  };
  positive("x_tolerance", x_tolerance, 1.0);
  positive("gradient_step", gradient_step, 0.5);
  positive("inequality_tolerance", inequality_tolerance, 1.0);
}

const char* to_string(NlpTermination t) {
  switch (t) {
    case NlpTermination::Converged: return "converged";
    case NlpTermination::Infeasible: return "infeasible";
    case NlpTermination::EvaluationLimit: return "evaluation_limit";
    case NlpTermination::SeedUndefined: return "seed_undefined";
    case NlpTermination::Failure: return "failure";
    case NlpTermination::Interrupted: return "interrupted";
  }
  return "failure";
}

std::unique_ptr<NlpSolver> make_nlp_solver(const NlpOptions& options) {
  options.validate();
  if (options.algorithm == "auglag") return make_auglag_solver(options);
  return make_slsqp_solver(options);
}

}  // namespace theo
