#include "engine/optimize/nlp_solver.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"

namespace theo {

// The method files (one per algorithm).
std::unique_ptr<NlpSolver> make_slsqp_solver(const NlpOptions& options);
std::unique_ptr<NlpSolver> make_auglag_solver(const NlpOptions& options);

std::vector<std::string> nlp_algorithms() { return {"slsqp", "auglag"}; }

namespace {

std::string algorithm_list() {
  std::string list;
  for (const auto& a : nlp_algorithms()) list += (list.empty() ? "" : ", ") + a;
  return list;
}

}  // namespace

std::optional<FieldViolation> NlpOptions::violation() const {
  const auto known = nlp_algorithms();
  if (std::find(known.begin(), known.end(), algorithm) == known.end()) {
    return FieldViolation{"algorithm", NAN, "one of " + algorithm_list()};
  }
  if (auto v = range_violation("max_evaluations", double(max_evaluations), kMaxEvaluations)) return v;
  if (auto v = range_violation("x_tolerance", x_tolerance, kXTolerance)) return v;
  if (auto v = range_violation("gradient_step", gradient_step, kGradientStep)) return v;
  return range_violation("inequality_tolerance", inequality_tolerance, kInequalityTolerance);
}

void NlpOptions::validate() const {
  const auto v = violation();
  if (v && v->field == "algorithm") {
    throw ConfigError("algorithm = \"" + algorithm + "\": expected one of " + algorithm_list());
  }
  throw_if_violated(v);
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
