#pragma once
/// A piecewise-linear table y(x) with strictly increasing x, clamped at both ends.
/// One implementation serves drag vs Mach, thrust vs time, tabular atmospheres and any other curve.
/// Lookups are const and thread-safe; the hinted form keeps the last interval in a caller-owned
/// cursor (thesis §2.7: searching from the previous index doubled THEO's speed).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace theo {

class Table1D {
 public:
  Table1D() = default;
  /// Throws ConfigError naming `what` if the sizes differ, fewer than 1 point, x not strictly
  /// increasing, or any value non-finite.
  Table1D(std::vector<double> x, std::vector<double> y, const std::string& what);

  /// Value at x (binary search). Clamped to the end values outside [x_front, x_back].
  double at(double x) const;
  /// Value at x, starting the search from `hint` (an interval index kept by the caller).
  /// Inline: the right-hand side calls it twice per evaluation (drag and lift vs Mach).
  double at(double x, std::size_t& hint) const {
    if (x_.size() == 1 || x <= x_.front()) return y_.front();
    if (x >= x_.back()) return y_.back();
    const std::size_t i = locate(x, hint);
    return y_[i] + (x - x_[i]) * slope_[i];
  }
  /// Slope dy/dx of the interval containing x (0 outside the table: clamped).
  double slope(double x, std::size_t& hint) const;

  std::span<const double> x() const { return x_; }
  std::span<const double> y() const { return y_; }
  bool empty() const { return x_.empty(); }
  /// Integral of y dx over the whole table (trapezoid, exact for the linear interpolant).
  double integral() const;

 private:
  /// i with x_[i] <= x < x_[i+1], 0 <= i <= n-2, for x strictly inside the table, from `hint`.
  std::size_t locate(double x, std::size_t& hint) const {
    const std::size_t last = x_.size() - 2;
    std::size_t i = hint < last ? hint : last;
    if (x >= x_[i]) {
      while (i < last && x >= x_[i + 1]) ++i;  // walk forward: the common case in time-marching
    } else if (i > 0 && x >= x_[i - 1]) {
      --i;
    } else {
      i = search(x);
    }
    hint = i;
    return i;
  }
  /// Binary search for locate's interval (the hint was more than one interval off).
  std::size_t search(double x) const;
  std::vector<double> x_;
  std::vector<double> y_;
  std::vector<double> slope_;  ///< (y[i+1] - y[i]) / (x[i+1] - x[i]), precomputed: lookups do not divide
};

}  // namespace theo
