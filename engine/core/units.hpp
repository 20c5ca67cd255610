#pragma once
/// Named unit conversions and physical constants. THEO is SI internally; the thesis's English units
/// (psf, ft, lbf, BTU/ft^2/s) are converted only at the edges, through these constants.
#include <numbers>

namespace theo::units {

inline constexpr double kPi = std::numbers::pi;
/// Degrees to radians.
inline constexpr double kRadPerDeg = kPi / 180.0;
/// Radians to degrees.
inline constexpr double kDegPerRad = 180.0 / kPi;

/// Standard gravity g0 [m/s^2] (CGPM 1901, exact): defines Isp in seconds (Isp = v_e / g0).
inline constexpr double kStandardGravity_m_s2 = 9.80665;

/// International foot [m] (exact).
inline constexpr double kMetrePerFoot = 0.3048;
/// Avoirdupois pound mass [kg] (exact).
inline constexpr double kKgPerPoundMass = 0.45359237;
/// Pound force [N] = lbm * g0 (exact).
inline constexpr double kNewtonPerPoundForce = kKgPerPoundMass * kStandardGravity_m_s2;
/// Pound per square foot [Pa]: the thesis states dynamic-pressure limits in psf.
inline constexpr double kPascalPerPsf = kNewtonPerPoundForce / (kMetrePerFoot * kMetrePerFoot);
/// International Table BTU [J] (exact by definition: 1055.05585262 J).
inline constexpr double kJoulePerBtu = 1055.05585262;
/// BTU/(ft^2 s) [W/m^2]: the thesis states heating rates in these units (Eq. 3.5, 0.1 BTU/ft^2 s).
inline constexpr double kWattPerM2PerBtuPerFt2S = kJoulePerBtu / (kMetrePerFoot * kMetrePerFoot);

}  // namespace theo::units
