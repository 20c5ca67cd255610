/// NlpOptions' rules and the list of methods, apart from the solvers themselves (nlp_solver.cpp),
/// so that what names or checks an option (the study loader, its reference) links no NLopt.
#include <algorithm>
#include <cmath>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"
#include "engine/optimize/nlp_solver.hpp"

namespace theo {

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

}  // namespace theo
