#include "engine/design/sweep_grid.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"

namespace theo {

std::vector<double> range_values(double min, double max, double step, const std::string& what) {
  const auto fail = [&](const std::string& why) { throw ConfigError(what + ": " + why); };
  if (!std::isfinite(min) || !std::isfinite(max)) fail("min and max must be finite");
  if (!std::isfinite(step) || step == 0.0) {
    fail("step = " + number_text(step) + ": must be finite and non-zero");
  }
  if (min == max) return {min};
  if ((max - min) * step < 0.0) {
    fail("step = " + number_text(step) + " points away from max = " + number_text(max) + " (from min = " + number_text(min) +
         "): use step = " + number_text(-step));
  }
  const double span = (max - min) / step;  // >= 0
  const double steps = std::floor(span + 1e-9);
  // Counted before anything is allocated: a huge range is refused, not materialized.
  if (steps + 1 > double(kMaxAxisValues)) {
    fail("step = " + number_text(step) + " gives " + number_text(steps + 1) + " values from " + number_text(min) +
         " to " + number_text(max) + ": at most " + std::to_string(kMaxAxisValues) + " per axis");
  }
  // Decimal inputs (0.05, -0.35) give decimal values: with d the fewest decimals that make min
  // and step integers, compute (m + k s) / 10^d exactly in integers, so -0.35 - 2 * 0.05 is the
  // double nearest -0.45, not -0.44999999999999996.
  // A value "is" a d-decimal when the d-decimal nearest it reads back as exactly that double
  // (integer / 10^d is correctly rounded for 10^d and the integer exact); otherwise (1/3, pi)
  // the values are min + k step and start exactly at min.
  double scale = 1.0;
  bool decimal = false;
  for (int d = 0; d <= 12; ++d, scale *= 10.0) {
    const double ms = std::round(min * scale), ss = std::round(step * scale);
    decimal = std::abs(ms) < 9e15 && std::abs(ss) < 9e15 && ms / scale == min && ss / scale == step;
    if (decimal) break;
  }
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(steps) + 1);
  for (double k = 0; k <= steps; ++k) {
    v.push_back(decimal ? (std::round(min * scale) + k * std::round(step * scale)) / scale : min + k * step);
  }
  // The maximum is included within rounding: land on it exactly.
  if (std::abs(v.back() - max) <= 1e-9 * std::abs(step)) v.back() = max;
  return v;
}

SweepGrid::SweepGrid(std::vector<SweepAxis> axes) : axes_(std::move(axes)) {
  count_ = 1;
  for (const SweepAxis& a : axes_) {
    if (a.values.empty()) throw ConfigError("sweep axis " + a.name + ": no values");
    if (count_ > std::numeric_limits<std::uint64_t>::max() / a.values.size()) {  // checked: never wraps
      std::string sizes;
      for (const SweepAxis& b : axes_) sizes += (sizes.empty() ? "" : " x ") + std::to_string(b.values.size());
      throw ConfigError("sweep grid: " + sizes + " cases is more than 2^64 - 1");
    }
    count_ *= a.values.size();
  }
}

std::vector<std::size_t> SweepGrid::coordinates(std::uint64_t case_index) const {
  std::vector<std::size_t> c(axes_.size());
  for (std::size_t k = axes_.size(); k-- > 0;) {
    const std::uint64_t n = axes_[k].values.size();
    c[k] = static_cast<std::size_t>(case_index % n);
    case_index /= n;
  }
  return c;
}

std::vector<double> SweepGrid::values(std::uint64_t case_index) const {
  const auto c = coordinates(case_index);
  std::vector<double> v(axes_.size());
  for (std::size_t k = 0; k < axes_.size(); ++k) v[k] = axes_[k].values[c[k]];
  return v;
}

std::string SweepGrid::describe(const std::vector<std::string>& notes) const {
  std::ostringstream os;
  os.precision(10);
  for (std::size_t k = 0; k < axes_.size(); ++k) {
    const SweepAxis& a = axes_[k];
    os << "  " << a.name << ": " << a.values.size() << " value" << (a.values.size() == 1 ? "" : "s")
       << " [" << a.values.front();
    if (a.values.size() > 1) os << " .. " << a.values.back();
    os << "] " << a.units;
    if (k < notes.size() && !notes[k].empty()) os << "  (" << notes[k] << ")";
    os << "\n";
  }
  os << "  cases: " << count_ << "\n";
  return os.str();
}

}  // namespace theo
