#pragma once
/// A design space: the dimensions a study varies, each a design parameter (the registry,
/// design_parameters.hpp) with a domain: a sweep axis (a list of values), an integer enumeration
/// (each value an optimization of its own), continuous bounds (an optimizer variable), or a
/// dispersion (a Monte Carlo run's distribution, engine/design/dispersion.hpp). A design point is
/// one value per dimension, in the space's order and the parameters' study units. `configure` is
/// the one place design values are written into a configuration: sweeps, their shared rises, the
/// optimizer, its seed sweep, its integer combinations and Monte Carlo samples all go through it.
/// The cases of a space are its grid's points (a sweep) or its samples (every dimension a
/// dispersion): `case_count` and `case_point` serve both, so the sweep engine flies either.
/// Immutable and thread-safe.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/design/design_parameters.hpp"
#include "engine/design/dispersion.hpp"
#include "engine/design/sweep_grid.hpp"

namespace theo {

/// A sweep axis: the values in sweep order.
struct GridValues {
  std::vector<double> values;
};
/// Integers enumerated one by one (an optimizer's outer loop).
struct IntegerChoices {
  std::vector<double> values;
};
/// Continuous bounds, min < max.
struct Interval {
  double min = 0.0, max = 0.0;
};

struct DesignDimension {
  DesignParameter parameter;
  std::variant<GridValues, IntegerChoices, Interval, Dispersion> domain;
};

/// How many samples a Monte Carlo space draws and from which seed (engine/design/sample_stream.hpp).
struct SamplePlan {
  std::uint64_t seed = 1;
  std::uint64_t samples = 1000;
  static constexpr ValueRange kSamples = ranges::kCount;
};

/// One value per dimension of a DesignSpace, in its order (study units).
using DesignPoint = std::vector<double>;

class DesignSpace {
 public:
  DesignSpace() = default;
  /// The dimensions in order; their sweep axes make the grid (first outermost). The caller has
  /// checked each value against its parameter (the study loader names file and key).
  explicit DesignSpace(std::vector<DesignDimension> dimensions);
  /// A Monte Carlo space: every dimension a Dispersion (std::logic_error otherwise: a caller's bug),
  /// `plan.samples` cases.
  DesignSpace(std::vector<DesignDimension> dimensions, SamplePlan plan);

  const std::vector<DesignDimension>& dimensions() const { return dims_; }
  std::size_t size() const { return dims_.size(); }
  /// The index of the dimension of canonical key `key`, if there is one.
  std::optional<std::size_t> index_of(std::string_view key) const;

  /// Sets each dimension's parameter in `config` to point[k] (study units), absolutely: a
  /// configuration may be reused from point to point.
  void configure(FlightConfig& config, std::span<const double> point) const;
  /// The point `config` is at: each dimension's value in it.
  DesignPoint point_in(const FlightConfig& config) const;

  /// The cases: the grid's (a sweep's space) or the samples (a Monte Carlo space).
  std::uint64_t case_count() const { return plan_ ? plan_->samples : grid_.case_count(); }
  /// Case `case_index`'s point: the grid point, or sample `case_index`'s draws.
  DesignPoint case_point(std::uint64_t case_index) const;
  /// The sample plan of a Monte Carlo space (none for any other).
  const std::optional<SamplePlan>& sample_plan() const { return plan_; }

  /// The grid of the dimensions that are sweep axes (every dimension of a sweep's space).
  const SweepGrid& grid() const { return grid_; }
  /// Point `case_index` of the grid (every dimension a sweep axis).
  DesignPoint grid_point(std::uint64_t case_index) const { return grid_.values(case_index); }
  /// `base` configured at case `case_index` (for re-flying a row).
  FlightConfig case_config(const FlightConfig& base, std::uint64_t case_index) const;

  /// Combinations of the integer dimensions (1 without any), and combination `k`: their values in
  /// dimension order, the first outermost.
  std::size_t combination_count() const;
  std::vector<double> combination(std::size_t k) const;

  /// Whether some point of the space breaks the pitch program's order rule (events in time
  /// order and disjoint) on `base`, which keeps it: the text "pitch events overlap for KEY = V ...:
  /// <the rule's message>" naming the values that do, or nothing. Exact for a space of any size:
  /// the rule compares each event with the one before it, whose start, duration and the next start
  /// are separate dimensions (or fixed), so the worst case of each pair is a point of the space
  /// (an interval's worst end, or the axis value that overlaps most).
  std::optional<std::string> pitch_overlap(const FlightConfig& base) const;
  /// The same for each core stage's throttle events (time windows in time order and disjoint:
  /// "throttle events overlap for KEY = V ...: ..."; a Mach window's end above its start: "a Mach
  /// window ends at or below its start for KEY = V ...: ..."), or nothing.
  std::optional<std::string> throttle_overlap(const FlightConfig& base) const;
  /// The first dimension that sets a pitch event which cannot start before `engagement_s` [s]
  /// anywhere in the space (its earliest start: the least of its start_s, or for a chained event
  /// the earliest end before it plus its least gap): under closed-loop guidance engaged then, the
  /// event is never flown, so the dimension changes nothing. A message naming the key, the
  /// earliest start and the engagement, or none.
  std::optional<std::string> unflown_under_guidance(const FlightConfig& base, double engagement_s) const;

 private:
  std::vector<DesignDimension> dims_;
  SweepGrid grid_;
  std::optional<SamplePlan> plan_;
  std::vector<std::uint64_t> streams_;  ///< each dimension's sample stream (a Monte Carlo space)
};

}  // namespace theo
