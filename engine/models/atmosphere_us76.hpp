#pragma once
/// U.S. Standard Atmosphere 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562).
/// Below 86 km geometric: the standard's defining formulas (geopotential altitude, seven layers with
/// linear molecular-scale-temperature gradients, hydrostatic pressure). 86–1000 km: the standard's
/// tabulated data, interpolated so that pressure and density stay continuous (the thesis's model,
/// Appendix A, sets them to zero above 120 km; we do not). Above 1000 km: see the .cpp.
/// Lookups read a C1 piecewise-cubic tabulation of these formulas (relative deviation < 1e-8,
/// no exp/log per call); `exact` evaluates the formulas themselves.
#include <cstddef>

#include "engine/models/atmosphere_state.hpp"
#include "engine/models/us76_tabulation.hpp"

namespace theo {

namespace us76_detail {
struct Model;
}  // namespace us76_detail

class Us76Atmosphere {
 public:
  /// Holds the one tabulation (built on first use, thread-safe), so lookups need no guard.
  Us76Atmosphere();
  /// Air at geometric altitude `altitude_m` [m] above the ellipsoid. `hint` is unused (the
  /// tabulation is indexed by altitude bins).
  AtmosphereState at(double altitude_m, std::size_t& /*hint*/) const {
    using us76_detail::Tabulation;
    if (!(altitude_m >= Tabulation::kBottom_m && altitude_m <= Tabulation::kTop_m)) return outside_table(altitude_m);
    return Tabulation::state(table_->values(altitude_m));
  }
  /// d(density)/d(altitude) of the tabulation [kg/m^4]: the derivative of the density's cubic
  /// piece (0 below the bottom, where `at` clamps; the exponential's slope above 1000 km).
  double density_gradient_kg_m4(double altitude_m, std::size_t& hint) const;
  /// d(speed of sound)/d(altitude) of the tabulation [1/s]: the derivative of the speed of
  /// sound's cubic piece (0 above 1000 km, where T is constant, and below the bottom, where `at`
  /// clamps).
  double sound_speed_gradient_1_s(double altitude_m, std::size_t& hint) const;
  /// The standard's formulas evaluated directly (exp/log per call): the tabulation's reference.
  static AtmosphereState exact(double altitude_m);
  /// Same, without a cursor.
  AtmosphereState at(double altitude_m) const {
    std::size_t hint = 0;
    return at(altitude_m, hint);
  }

 private:
  /// `at` below the bottom (the -5 km state), above the top (the exponential) or at NaN (NaN).
  AtmosphereState outside_table(double altitude_m) const;
  /// d(quantity q)/d(altitude) as `at` defines it: 0 below the bottom, where `at` clamps; NaN at a
  /// NaN altitude; above the top, where T and M are constant, the density's is rho d ln P/dz and
  /// the speed of sound's 0; the cubic piece's derivative in between.
  double gradient(double altitude_m, us76_detail::Tabulation::Quantity q, std::size_t& hint) const;

  const us76_detail::Model* model_;
  const us76_detail::Tabulation* table_;  ///< model_'s pieces
};

}  // namespace theo
