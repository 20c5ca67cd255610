#pragma once
/// A Cartesian grid of design variables (thesis §2.5, Chapter 5): each axis is a list of values,
/// the grid is their product, enumerated with the first axis outermost and the last fastest
/// (THEO's nested DO loops). Immutable; case values are computed from the index, never stored.
#include <cstdint>
#include <string>
#include <vector>

namespace theo {

struct SweepAxis {
  std::string name;            ///< the swept parameter's key path, e.g. "pitch.primary.rate_deg_s"
  std::string units;           ///< units of the values (as in the study key)
  std::vector<double> values;  ///< in sweep order
};

/// Most values one axis may have (8 MB of doubles; a grid of them is far above any case_limit).
inline constexpr std::uint64_t kMaxAxisValues = 1'000'000;

/// Values min, min + step, ..., up to max inclusive within rounding (|residual| <= 1e-9 step).
/// The step must be finite, non-zero and point from min toward max (a descending range takes a
/// negative step); min == max gives one value. Throws ConfigError prefixed with `what`.
std::vector<double> range_values(double min, double max, double step, const std::string& what);

class SweepGrid {
 public:
  SweepGrid() = default;
  explicit SweepGrid(std::vector<SweepAxis> axes);

  const std::vector<SweepAxis>& axes() const { return axes_; }
  /// Number of cases: the product of the axis sizes.
  std::uint64_t case_count() const { return count_; }
  /// Index of `case_index` along each axis.
  std::vector<std::size_t> coordinates(std::uint64_t case_index) const;
  /// Axis values of `case_index`, in axis order.
  std::vector<double> values(std::uint64_t case_index) const;
  /// Human-readable one line per axis: "name: n values [first .. last] units", each followed by
  /// notes[k] in parentheses where `notes` has a non-empty one (where an axis comes from).
  std::string describe(const std::vector<std::string>& notes = {}) const;

 private:
  std::vector<SweepAxis> axes_;
  std::uint64_t count_ = 1;
};

}  // namespace theo
