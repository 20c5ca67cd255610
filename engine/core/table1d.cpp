#include "engine/core/table1d.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/config_error.hpp"

namespace theo {

Table1D::Table1D(std::vector<double> x, std::vector<double> y, const std::string& what)
    : x_(std::move(x)), y_(std::move(y)) {
  if (x_.size() != y_.size()) {
    throw ConfigError(what + ": " + std::to_string(x_.size()) + " abscissae but " +
                      std::to_string(y_.size()) + " values");
  }
  if (x_.empty()) throw ConfigError(what + ": table is empty: expected at least one row");
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (!std::isfinite(x_[i]) || !std::isfinite(y_[i])) {
      throw ConfigError(what + ": row " + std::to_string(i + 1) + " has a non-finite value");
    }
    if (i > 0 && !(x_[i] > x_[i - 1])) {
      throw ConfigError(what + ": row " + std::to_string(i + 1) + ": abscissa " +
                        std::to_string(x_[i]) + " is not greater than the previous " +
                        std::to_string(x_[i - 1]) + ": expected strictly increasing");
    }
  }
  for (std::size_t i = 0; i + 1 < x_.size(); ++i) slope_.push_back((y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]));
}

std::size_t Table1D::search(double x) const {
  const auto i = static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin());
  return (i == 0) ? 0 : std::min(i - 1, x_.size() - 2);
}

double Table1D::at(double x) const {
  std::size_t hint = 0;
  if (x_.size() > 2) {
    const auto it = std::upper_bound(x_.begin(), x_.end(), x);
    hint = (it == x_.begin()) ? 0 : static_cast<std::size_t>(it - x_.begin()) - 1;
  }
  return at(x, hint);
}

double Table1D::slope(double x, std::size_t& hint) const {
  if (x_.size() == 1 || x <= x_.front() || x >= x_.back()) return 0.0;
  return slope_[locate(x, hint)];
}

double Table1D::integral() const {
  double sum = 0.0;
  for (std::size_t i = 1; i < x_.size(); ++i) sum += 0.5 * (y_[i] + y_[i - 1]) * (x_[i] - x_[i - 1]);
  return sum;
}

}  // namespace theo
