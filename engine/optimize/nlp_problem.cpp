#include "engine/optimize/nlp_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace theo {

double constraint_violation(const NlpValues& v, double equality_tolerance, double inequality_tolerance) {
  if (!v.defined) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (double h : v.equality) worst = std::max(worst, std::abs(h) - equality_tolerance);
  for (double g : v.inequality) worst = std::max(worst, g - inequality_tolerance);
  return std::isnan(worst) ? std::numeric_limits<double>::infinity() : worst;
}

}  // namespace theo
