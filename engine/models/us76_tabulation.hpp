#pragma once
/// The lookup half of the US76 tabulation (how it is built: engine/models/atmosphere_us76.cpp).
/// Header-inline because the right-hand side reads it once per evaluation on its longest chain
/// of dependent operations (altitude, air, Mach number, drag): out of line, the call and the state
/// it returned through memory cost ~4 % of a sweep's wall time (bench/README.md, issue 10).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/models/atmosphere_state.hpp"

namespace theo::us76_detail {

/// Cubic Hermite pieces over [kBottom_m, kTop_m] for the four quantities of `Quantity`.
struct Tabulation {
  static constexpr double kBottom_m = -5000.0;  ///< the standard's lowest altitude [m]
  static constexpr double kTop_m = 1.0e6;       ///< the standard's highest altitude [m]
  /// The quantities, in the order of a piece's columns.
  enum Quantity : std::size_t { kTemperature, kSoundSpeed, kPressure, kDensity, kQuantities };
  /// One piece [base, base + width]: f = c0 + t (c1 + t (c2 + t c3)), t = (Z - base)/width, for f =
  /// T [K], speed of sound [m/s], P [Pa], rho [kg/m^3] (the columns of `c`).
  struct Piece {
    double inv_width_1_m;
    std::array<std::array<double, kQuantities>, 4> c;  ///< c[k][q]: coefficient of t^k of quantity q
  };
  std::vector<double> piece_base_m;  ///< piece lower ends, increasing; the last entry is the top (1000 km)
  std::vector<Piece> pieces;
  /// The piece index's bins: narrower than every piece, so that at most one piece boundary lies
  /// inside a bin (100 m, halved until narrower than the narrowest piece: 50 m for US76's).
  double inv_bin_width_1_m = 0.0;
  std::vector<std::uint16_t> first_piece_of_bin;  ///< piece holding each bin's lower end
  /// pieces.size() - 1, kept: the lookup would otherwise divide the vector's byte length by a
  /// piece's 136 bytes on every call.
  std::size_t last_piece = 0;

  /// Index of the piece holding Z in [kBottom_m, kTop_m]: the piece holding the lower end of Z's
  /// bin, or the next one. Without a loop: how many steps a loop takes is what a branch predictor
  /// cannot know when consecutive lookups are kilometres apart (stages of one step).
  std::size_t locate(double z_m) const {
    const auto bin = std::min(static_cast<std::size_t>((z_m - kBottom_m) * inv_bin_width_1_m), first_piece_of_bin.size() - 1);
    const std::size_t first = first_piece_of_bin[bin];
    const std::size_t i = first + static_cast<std::size_t>(z_m >= piece_base_m[first + 1]);
    return std::min(i, last_piece);  // Z = kTop_m is the last piece's upper end
  }
  /// The piece holding Z in [kBottom_m, kTop_m] and Z's position t in it [-].
  const Piece& piece(double z_m, double& t) const {
    const std::size_t i = locate(z_m);
    t = (z_m - piece_base_m[i]) * pieces[i].inv_width_1_m;
    return pieces[i];
  }
  /// The four quantities at Z in [kBottom_m, kTop_m]: Horner in lockstep over them (contiguous per
  /// power: the compiler pairs them into SIMD lanes).
  std::array<double, kQuantities> values(double z_m) const {
    double t = 0.0;
    const Piece& p = piece(z_m, t);
    std::array<double, kQuantities> f = p.c[3];
    for (int k = 2; k >= 0; --k) {
      for (std::size_t q = 0; q < kQuantities; ++q) f[q] = p.c[k][q] + t * f[q];
    }
    return f;
  }
  /// Altitude derivative [per m] of quantity q at Z in [kBottom_m, kTop_m].
  double gradient(double z_m, Quantity q) const {
    double t = 0.0;
    const Piece& p = piece(z_m, t);
    return (p.c[1][q] + t * (2.0 * p.c[2][q] + 3.0 * t * p.c[3][q])) * p.inv_width_1_m;
  }
  /// The air from the four quantities in the columns' order (`values`, a piece's c[0]).
  static AtmosphereState state(const std::array<double, kQuantities>& f) {
    return {f[kTemperature], f[kPressure], f[kDensity], f[kSoundSpeed]};
  }
};

}  // namespace theo::us76_detail
