/// U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, "the standard"), geometric altitude Z [m].
///
/// Regions and what we do in each:
///  * Z < -5 km (the standard's bottom): clamped to the -5 km state (constant), so lookups never
///    extrapolate the troposphere formula into nonsense; ascent trajectories never go there.
///  * -5 km <= Z < 86 km: the defining formulas. Geopotential altitude H = r0 Z / (r0 + Z), seven
///    layers of linear molecular-scale temperature T_M(H) (Table 4), hydrostatic pressure (Eqs. 33a,
///    33b), density rho = P M0 / (R* T_M) (Eq. 42), speed of sound a = sqrt(gamma R* T_M / M0)
///    (Eq. 50). Kinetic temperature T = T_M M/M0 with the standard's M/M0 ratio (Table 8) linearly
///    interpolated over 80-86 km, so T matches Table I there; below 80 km M/M0 = 1.
///  * 86 km <= Z <= 1000 km: kinetic temperature from the standard's closed forms (Eqs. 22-31:
///    isothermal 86-91 km, elliptical 91-110 km, linear 110-120 km, exponential towards
///    T_inf = 1000 K). Pressure from the standard's Table I at 87 nodes; between nodes ln P is the
///    cubic Hermite interpolant whose node slopes are the hydrostatic d ln P/dZ = -g M / (R* T)
///    (Eq. 33 with g = g0 (r0/(r0+Z))^2, tabulated M, closed-form T), so ln P is C1 and the error
///    between nodes is far below log-linear interpolation's (at 175 km: 0.004 % against Table I
///    instead of 0.5 %; the worst, 0.3 % at 100-105 km, is an inconsistency among published
///    values there). Density by the standard's definition rho = P M / (R* T)
///    (Eq. 42) with M linear between nodes; at the nodes this reproduces Table I's rho to 0.1 %.
///    The 86 km node is anchored to the lower model (P from the layer formula, M = M0 M/M0 of
///    Table 8, T = 186.8673 K), so P, rho and T are continuous at 86 km.
///    Speed of sound: the standard defines none above 86 km; we report sqrt(gamma R* T / M0) from
///    the kinetic temperature (a 0.02 % step at 86 km, where T_M = 186.946 K but T = 186.867 K).
///  * Z > 1000 km: T = T_inf = 1000 K, M = M(1000 km); P and rho continue exponentially with the
///    hydrostatic pressure scale height at 1000 km, R* T / (g M) = 288 km.
/// A NaN altitude returns NaN in every field.
///
/// Lookups (issue 10) do not evaluate these formulas: at construction the model is sampled into
/// cubic Hermite pieces in geometric altitude for T, the speed of sound (from T_M below 86 km, T
/// above; tabulated itself rather than its temperature, so that a lookup takes no square root on
/// the right-hand side's longest dependency chain, altitude to Mach number to drag), P and rho,
/// with exact values and slopes at the piece ends (so each is C1 inside a layer), a piece
/// boundary at every point where the formulas have a kink or a step (layer bases, the M/M0
/// nodes, 86 km, every Table I node), and pieces no wider than 1/40 of the local logarithmic
/// scale of P, T and rho (Hermite error bound (width/scale)^4/384 = 1e-9; measured worst 7e-9
/// near 110 km, where the elliptical T law curves most). A lookup (us76_tabulation.hpp) is a bin
/// lookup and four cubics, without exp, log or a square root; tests/test_atmosphere_us76.cpp
/// checks it against the formulas (`Us76Atmosphere::exact`).
#include "engine/models/atmosphere_us76.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/models/us76_constants.hpp"

namespace theo {
namespace {

using us76::kEarthRadius_m;
using us76::kGasConstant_J_kmol_K;
using us76::kGravity_m_s2;
using us76::kMolarMass0_kg_kmol;

/// g0 M0 / R* [K/m']: the hydrostatic constant.
constexpr double kHydrostatic_K_m = kGravity_m_s2 * kMolarMass0_kg_kmol / kGasConstant_J_kmol_K;
/// M0 / R* [kg K/J]: rho = P (M0/R*) / T_M.
constexpr double kM0OverR_kg_K_J = kMolarMass0_kg_kmol / kGasConstant_J_kmol_K;

constexpr double kBottom_m = us76_detail::Tabulation::kBottom_m;
constexpr double kTop_m = us76_detail::Tabulation::kTop_m;
constexpr double kUpperBase_m = 86000.0;  ///< start of the upper atmosphere [m] (H = 84.852 km')
constexpr double kTinf_K = 1000.0;        ///< exospheric temperature T_inf [K]

// ---- Lower atmosphere: Table 4 of the standard. ----
struct LayerDef {
  double base_m;      ///< base geopotential altitude H_b [m']
  double lapse_K_m;   ///< molecular-scale temperature gradient L_M,b [K/m']
};
constexpr std::array<LayerDef, 7> kLayerDefs{{{0.0, -6.5e-3},
                                              {11000.0, 0.0},
                                              {20000.0, 1.0e-3},
                                              {32000.0, 2.8e-3},
                                              {47000.0, 0.0},
                                              {51000.0, -2.8e-3},
                                              {71000.0, -2.0e-3}}};
constexpr double kSeaLevelTemperature_K = 288.15;
constexpr double kSeaLevelPressure_Pa = 101325.0;

/// M/M0 over 80-86 km at 0.5 km steps (the standard's Table 8).
constexpr double kMolarRatioStart_m = 80000.0;
constexpr double kMolarRatioStep_m = 500.0;
constexpr std::array<double, 13> kMolarRatio{1.0,      0.999996, 0.999989, 0.999971, 0.999941,
                                             0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                             0.999694, 0.999641, 0.999579};

// ---- Upper atmosphere: the standard's Table I (geometric altitude), 86-1000 km. ----
// Altitude [km], pressure [Pa] and mean molecular weight M [kg/kmol] as published (Table I, part 3
// and 4, 5 significant figures for P, 4 for M), at the node set used by Regan, "Re-Entry Vehicle
// Dynamics" (AIAA, 1984) and transcribed in the COESA.jl package (github.com/danielmatz/COESA.jl).
// Every node lies on a whole kilometre (used by the O(1) interval lookup below).
struct UpperRow {
  double altitude_km;
  double pressure_pa;
  double molar_mass_kg_kmol;
};
constexpr std::array<UpperRow, 87> kUpperTable{{
    {86, 3.7338e-1, 28.95},  {87, 3.1259e-1, 28.95},  {88, 2.6173e-1, 28.94},
    {89, 2.1919e-1, 28.93},  {90, 1.8359e-1, 28.91},  {91, 1.5381e-1, 28.89},
    {93, 1.0801e-1, 28.82},  {95, 7.5966e-2, 28.73},  {97, 5.3571e-2, 28.62},
    {99, 3.7948e-2, 28.48},  {101, 2.7192e-2, 28.30}, {103, 1.9742e-2, 28.10},
    {105, 1.4477e-2, 27.88}, {107, 1.0751e-2, 27.64}, {109, 8.1142e-3, 27.39},
    {110, 7.1042e-3, 27.27}, {111, 6.2614e-3, 27.14}, {112, 5.5547e-3, 27.02},
    {113, 4.9570e-3, 26.90}, {114, 4.4473e-3, 26.79}, {115, 4.0096e-3, 26.68},
    {116, 3.6312e-3, 26.58}, {117, 3.3022e-3, 26.48}, {118, 3.0144e-3, 26.38},
    {119, 2.7615e-3, 26.29}, {120, 2.5382e-3, 26.20}, {125, 1.7354e-3, 25.80},
    {130, 1.2505e-3, 25.44}, {135, 9.3568e-4, 25.09}, {140, 7.2028e-4, 24.75},
    {145, 5.6691e-4, 24.42}, {150, 4.5422e-4, 24.10}, {160, 3.0395e-4, 23.49},
    {170, 2.1210e-4, 22.90}, {180, 1.5271e-4, 22.34}, {190, 1.1266e-4, 21.81},
    {200, 8.4736e-5, 21.30}, {210, 6.4756e-5, 20.83}, {220, 5.0149e-5, 20.37},
    {230, 3.9276e-5, 19.95}, {240, 3.1059e-5, 19.56}, {250, 2.4767e-5, 19.19},
    {260, 1.9894e-5, 18.85}, {270, 1.6083e-5, 18.53}, {280, 1.3076e-5, 18.24},
    {290, 1.0683e-5, 17.97}, {300, 8.7704e-6, 17.73}, {310, 7.2285e-6, 17.50},
    {320, 5.9796e-6, 17.29}, {330, 4.9630e-6, 17.09}, {340, 4.1320e-6, 16.91},
    {350, 3.4498e-6, 16.74}, {360, 2.8878e-6, 16.57}, {370, 2.4234e-6, 16.42},
    {380, 2.0384e-6, 16.27}, {390, 1.7184e-6, 16.13}, {400, 1.4518e-6, 15.98},
    {410, 1.2291e-6, 15.84}, {420, 1.0427e-6, 15.70}, {430, 8.8645e-7, 15.55},
    {440, 7.5517e-7, 15.40}, {450, 6.4468e-7, 15.25}, {460, 5.5155e-7, 15.08},
    {470, 4.7292e-7, 14.91}, {480, 4.0642e-7, 14.73}, {490, 3.5011e-7, 14.54},
    {500, 3.0236e-7, 14.33}, {525, 2.1200e-7, 13.76}, {550, 1.5137e-7, 13.09},
    {575, 1.1028e-7, 12.34}, {600, 8.2130e-8, 11.51}, {625, 6.2601e-8, 10.62},
    {650, 4.8865e-8, 9.72},  {675, 3.9048e-8, 8.83},  {700, 3.1908e-8, 8.00},
    {725, 2.6611e-8, 7.24},  {750, 2.2599e-8, 6.58},  {775, 1.9493e-8, 6.01},
    {800, 1.7036e-8, 5.54},  {825, 1.5051e-8, 5.16},  {850, 1.3415e-8, 4.85},
    {875, 1.2043e-8, 4.60},  {900, 1.0873e-8, 4.40},  {925, 9.8635e-9, 4.25},
    {950, 8.9816e-9, 4.12},  {975, 8.2043e-9, 4.02},  {1000, 7.5138e-9, 3.94},
}};
constexpr std::size_t kUpperIntervals = kUpperTable.size() - 1;
/// Number of whole-kilometre bins between 86 and 1000 km.
constexpr std::size_t kKmBins = 1000 - 86;

/// Acceleration of gravity [m/s^2] at geometric altitude z_m [m] (the standard's Eq. 17).
double gravity_m_s2(double z_m) {
  const double ratio = kEarthRadius_m / (kEarthRadius_m + z_m);
  return kGravity_m_s2 * ratio * ratio;
}

/// Kinetic temperature [K] for 86 km <= Z <= 1000 km (the standard's Eqs. 22-31).
double upper_temperature_k(double z_m) {
  if (z_m <= 91000.0) return 186.8673;
  if (z_m <= 110000.0) {
    constexpr double kTc_K = 263.1905, kA_K = -76.3232, ka_m = -19942.9;
    const double u = (z_m - 91000.0) / ka_m;
    return kTc_K + kA_K * std::sqrt(std::max(0.0, 1.0 - u * u));
  }
  if (z_m <= 120000.0) return 240.0 + 12.0e-3 * (z_m - 110000.0);
  constexpr double kT10_K = 360.0, kZ10_m = 120000.0, kLambda_1_m = 0.01875e-3;
  const double xi_m = (z_m - kZ10_m) * (kEarthRadius_m + kZ10_m) / (kEarthRadius_m + z_m);
  return kTinf_K - (kTinf_K - kT10_K) * std::exp(-kLambda_1_m * xi_m);
}

}  // namespace

namespace us76_detail {

/// Everything derived from the tables once; the lookup only reads it.
struct Model {
  struct Layer {
    double base_m;          ///< H_b [m']
    double base_temp_K;     ///< T_M,b [K]
    double lapse_K_m;       ///< L_M,b [K/m']
    double log_pressure;    ///< isothermal: ln P_b; gradient: ln P_b + e ln T_M,b  (P in Pa)
    double exponent;        ///< isothermal: g0 M0 / (R* T_M,b) [1/m']; gradient: g0 M0/(R* L) [-]
  };
  /// One table interval [Z_i, Z_i+1]: ln P = c0 + t (c1 + t (c2 + t c3)), t = (Z - Z_i)/width.
  struct Interval {
    double base_m;            ///< Z_i [m]
    double inv_width_1_m;     ///< 1 / (Z_i+1 - Z_i) [1/m]
    double c0, c1, c2, c3;    ///< cubic Hermite coefficients of ln(P / 1 Pa) in t [-]
    double molar_mass_kg_kmol;        ///< M_i [kg/kmol]
    double molar_mass_step_kg_kmol;   ///< M_i+1 - M_i [kg/kmol]
  };
  std::array<Layer, kLayerDefs.size()> layers{};
  Tabulation table;  ///< the lookup's pieces
  std::array<Interval, kUpperIntervals> intervals{};
  std::array<std::uint8_t, kKmBins> interval_of_km{};  ///< bin [86+k, 87+k) km -> interval
  AtmosphereState bottom{};                            ///< state at -5 km
  double top_log_pressure = 0.0;            ///< ln(P / 1 Pa) at 1000 km
  double top_log_pressure_slope_1_m = 0.0;  ///< hydrostatic d ln P / dZ at 1000 km [1/m]
  double top_molar_mass_kg_kmol = 0.0;      ///< M at 1000 km [kg/kmol]

  /// Pressure [Pa] and molecular-scale temperature [K] at geopotential H [m'] (below 84.852 km').
  void lower(double h_m, double& tm_K, double& p_Pa) const {
    std::size_t b = layers.size() - 1;
    while (b > 0 && h_m < layers[b].base_m) --b;
    const Layer& l = layers[b];
    if (l.lapse_K_m == 0.0) {
      tm_K = l.base_temp_K;
      p_Pa = std::exp(l.log_pressure - l.exponent * (h_m - l.base_m));
    } else {
      tm_K = l.base_temp_K + l.lapse_K_m * (h_m - l.base_m);
      p_Pa = std::exp(l.log_pressure - l.exponent * std::log(tm_K));
    }
  }

  AtmosphereState lower_state(double z_m) const {
    const double h_m = kEarthRadius_m * z_m / (kEarthRadius_m + z_m);
    double tm_K = 0.0, p_Pa = 0.0;
    lower(h_m, tm_K, p_Pa);
    double molar_ratio = 1.0;
    if (z_m > kMolarRatioStart_m) {
      const double s = (z_m - kMolarRatioStart_m) / kMolarRatioStep_m;
      const std::size_t i = std::min(static_cast<std::size_t>(s), kMolarRatio.size() - 2);
      molar_ratio = kMolarRatio[i] + (s - static_cast<double>(i)) * (kMolarRatio[i + 1] - kMolarRatio[i]);
    }
    return {tm_K * molar_ratio, p_Pa, p_Pa * kM0OverR_kg_K_J / tm_K, us76::speed_of_sound_m_s(tm_K)};
  }

  /// The formulas at Z in [-5 km, 1000 km].
  AtmosphereState exact(double z_m) const {
    if (z_m < kUpperBase_m) return lower_state(z_m);
    const std::size_t km = std::min(static_cast<std::size_t>((z_m - kUpperBase_m) * 1.0e-3), kKmBins - 1);
    const Interval& iv = intervals[interval_of_km[km]];
    const double t = (z_m - iv.base_m) * iv.inv_width_1_m;
    const double p_Pa = std::exp(iv.c0 + t * (iv.c1 + t * (iv.c2 + t * iv.c3)));
    const double molar_mass = iv.molar_mass_kg_kmol + t * iv.molar_mass_step_kg_kmol;
    const double temperature_K = upper_temperature_k(z_m);
    return {temperature_K, p_Pa, p_Pa * molar_mass / (kGasConstant_J_kmol_K * temperature_K),
            us76::speed_of_sound_m_s(temperature_K)};
  }

  /// The tabulated quantities at Z from `exact`, in the pieces' column order (Tabulation::state's
  /// inverse).
  std::array<double, Tabulation::kQuantities> sample(double z_m) const {
    const AtmosphereState s = exact(z_m);
    std::array<double, Tabulation::kQuantities> f{};
    f[Tabulation::kTemperature] = s.temperature_k;
    f[Tabulation::kSoundSpeed] = s.speed_of_sound_m_s;
    f[Tabulation::kPressure] = s.pressure_pa;
    f[Tabulation::kDensity] = s.density_kg_m3;
    return f;
  }

  /// One-sided limits of `sample` and of its slope d/dZ at a piece end `z_m`, from inside the
  /// piece (`direction` +1: the piece lies above; -1: below), so that a step or kink of the
  /// formulas exactly at the end (layer base, 110 km, 86 km) never leaks in: quadratic through
  /// the samples at 0.5, 1, 1.5 m inside (truncation ~1e-10, rounding ~1e-12 relative).
  void end_limits(double z_m, double direction, std::array<double, 4>& value, std::array<double, 4>& slope) const {
    const double h = 0.5 * direction;
    const auto f1 = sample(z_m + h), f2 = sample(z_m + 2 * h), f3 = sample(z_m + 3 * h);
    for (std::size_t k = 0; k < 4; ++k) {
      value[k] = 3.0 * f1[k] - 3.0 * f2[k] + f3[k];
      slope[k] = (-5.0 * f1[k] + 8.0 * f2[k] - 3.0 * f3[k]) / (2.0 * h);
    }
  }

  /// Cuts [-5 km, 1000 km] into Hermite pieces (see the file comment).
  void tabulate() {
    constexpr double kScaleFraction = 1.0 / 40.0;  // piece width / local log scale of P and T
    std::vector<double> joints{kBottom_m};
    for (std::size_t b = 1; b < kLayerDefs.size(); ++b) {
      const double h = kLayerDefs[b].base_m;
      joints.push_back(kEarthRadius_m * h / (kEarthRadius_m - h));  // geometric Z of H_b
    }
    for (std::size_t i = 0; i + 1 < kMolarRatio.size(); ++i) joints.push_back(kMolarRatioStart_m + kMolarRatioStep_m * i);
    for (const UpperRow& row : kUpperTable) joints.push_back(row.altitude_km * 1000.0);
    std::sort(joints.begin(), joints.end());
    joints.erase(std::unique(joints.begin(), joints.end()), joints.end());
    for (std::size_t j = 0; j + 1 < joints.size(); ++j) {
      const double lo = joints[j], hi = joints[j + 1];
      std::array<double, 4> v{}, d{};
      end_limits(lo, 1.0, v, d);
      const double log_rate_1_m = std::abs(d[2] / v[2]) + std::abs(d[0] / v[0]) + std::abs(d[3] / v[3]);
      const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) * log_rate_1_m / kScaleFraction)));
      for (int k = 0; k < n; ++k) {
        const double z0 = lo + (hi - lo) * k / n, z1 = (k + 1 == n) ? hi : lo + (hi - lo) * (k + 1) / n;
        const double w = z1 - z0;
        std::array<double, 4> f0{}, s0{}, f1{}, s1{};
        end_limits(z0, 1.0, f0, s0);
        end_limits(z1, -1.0, f1, s1);
        Tabulation::Piece p{1.0 / w, {}};
        for (std::size_t q = 0; q < 4; ++q) {
          const double m0 = s0[q] * w, m1 = s1[q] * w;
          p.c[0][q] = f0[q];
          p.c[1][q] = m0;
          p.c[2][q] = 3.0 * (f1[q] - f0[q]) - 2.0 * m0 - m1;
          p.c[3][q] = 2.0 * (f0[q] - f1[q]) + m0 + m1;
        }
        table.piece_base_m.push_back(z0);
        table.pieces.push_back(p);
      }
    }
    table.piece_base_m.push_back(kTop_m);
    table.last_piece = table.pieces.size() - 1;
    double narrowest_m = kTop_m - kBottom_m;
    for (std::size_t k = 0; k < table.pieces.size(); ++k) {
      narrowest_m = std::min(narrowest_m, table.piece_base_m[k + 1] - table.piece_base_m[k]);
    }
    constexpr double kLargestBin_m = 100.0;
    double bin_m = kLargestBin_m;
    while (bin_m >= narrowest_m) bin_m *= 0.5;  // exact halvings: the bins' ends stay exact
    table.inv_bin_width_1_m = 1.0 / bin_m;
    const auto bins = static_cast<std::size_t>((kTop_m - kBottom_m) / bin_m) + 1;
    std::size_t i = 0;
    for (std::size_t k = 0; k < bins; ++k) {
      const double z = kBottom_m + static_cast<double>(k) * bin_m;
      while (i < table.last_piece && z >= table.piece_base_m[i + 1]) ++i;
      table.first_piece_of_bin.push_back(static_cast<std::uint16_t>(i));
    }
  }

  Model() {
    double temp_K = kSeaLevelTemperature_K;
    double base_log_p = std::log(kSeaLevelPressure_Pa);
    for (std::size_t b = 0; b < layers.size(); ++b) {
      const LayerDef& d = kLayerDefs[b];
      const bool isothermal = d.lapse_K_m == 0.0;
      const double exponent = kHydrostatic_K_m / (isothermal ? temp_K : d.lapse_K_m);
      const double base_log_pressure = isothermal ? base_log_p : base_log_p + exponent * std::log(temp_K);
      layers[b] = {d.base_m, temp_K, d.lapse_K_m, base_log_pressure, exponent};
      if (b + 1 == layers.size()) break;
      const double thickness_m = kLayerDefs[b + 1].base_m - d.base_m;
      temp_K += d.lapse_K_m * thickness_m;  // next layer's base T_M,b and ln P_b
      base_log_p = isothermal ? base_log_p - exponent * thickness_m : base_log_pressure - exponent * std::log(temp_K);
    }

    std::array<double, kUpperTable.size()> z_m{}, log_p{}, molar_mass{}, log_p_slope{};
    for (std::size_t i = 0; i < kUpperTable.size(); ++i) {
      z_m[i] = kUpperTable[i].altitude_km * 1000.0;
      log_p[i] = std::log(kUpperTable[i].pressure_pa);
      molar_mass[i] = kUpperTable[i].molar_mass_kg_kmol;
    }
    // Anchor the 86 km node to the lower model (continuity; the table rounds P and M there).
    log_p[0] = std::log(lower_state(kUpperBase_m).pressure_pa);
    molar_mass[0] = kMolarMass0_kg_kmol * kMolarRatio.back();
    for (std::size_t i = 0; i < kUpperTable.size(); ++i) {
      log_p_slope[i] = -gravity_m_s2(z_m[i]) * molar_mass[i] /
                       (kGasConstant_J_kmol_K * upper_temperature_k(z_m[i]));
    }
    for (std::size_t i = 0; i < kUpperIntervals; ++i) {
      const double width_m = z_m[i + 1] - z_m[i];
      const double p0 = log_p[i], p1 = log_p[i + 1];
      const double m0 = log_p_slope[i] * width_m, m1 = log_p_slope[i + 1] * width_m;
      intervals[i] = {z_m[i], 1.0 / width_m, p0, m0, 3.0 * (p1 - p0) - 2.0 * m0 - m1,
                      2.0 * (p0 - p1) + m0 + m1, molar_mass[i], molar_mass[i + 1] - molar_mass[i]};
      const auto first_km = static_cast<std::size_t>(kUpperTable[i].altitude_km) - 86;
      const auto last_km = static_cast<std::size_t>(kUpperTable[i + 1].altitude_km) - 86;
      for (std::size_t k = first_km; k < last_km; ++k) interval_of_km[k] = static_cast<std::uint8_t>(i);
    }
    top_log_pressure = log_p.back();
    top_log_pressure_slope_1_m = log_p_slope.back();
    top_molar_mass_kg_kmol = molar_mass.back();
    tabulate();
    const Tabulation::Piece& first = table.pieces.front();  // clamp to the tabulated -5 km state: no step there
    bottom = Tabulation::state(first.c[0]);
  }
};

}  // namespace us76_detail

namespace {

using us76_detail::Model;
using us76_detail::Tabulation;

const Model& model() {
  static const Model m;  // thread-safe one-time initialisation
  return m;
}

}  // namespace

Us76Atmosphere::Us76Atmosphere() : model_(&model()), table_(&model_->table) {}

AtmosphereState Us76Atmosphere::outside_table(double altitude_m) const {
  const Model& m = *model_;
  if (altitude_m < kBottom_m) return m.bottom;
  if (altitude_m > kTop_m) {
    const double p_Pa =
        std::exp(m.top_log_pressure + m.top_log_pressure_slope_1_m * (altitude_m - kTop_m));
    return {kTinf_K, p_Pa, p_Pa * m.top_molar_mass_kg_kmol / (kGasConstant_J_kmol_K * kTinf_K),
            us76::speed_of_sound_m_s(kTinf_K)};
  }
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  return {nan, nan, nan, nan};
}

// Forced inline into its two callers, as the tabulation's own gradient (a call here costs more
// than the branch on q, which is a constant after inlining).
[[gnu::always_inline]] inline double Us76Atmosphere::gradient(double altitude_m, Tabulation::Quantity q,
                                                              std::size_t& hint) const {
  if (!(altitude_m >= kBottom_m)) return altitude_m < kBottom_m ? 0.0 : std::numeric_limits<double>::quiet_NaN();
  if (altitude_m > kTop_m) {
    // Above the top T and M are constant, so rho is proportional to P: d rho/dz = rho d ln P/dz.
    return q == Tabulation::kDensity ? at(altitude_m, hint).density_kg_m3 * model_->top_log_pressure_slope_1_m : 0.0;
  }
  return table_->gradient(altitude_m, q);
}

double Us76Atmosphere::density_gradient_kg_m4(double altitude_m, std::size_t& hint) const {
  return gradient(altitude_m, Tabulation::kDensity, hint);
}

double Us76Atmosphere::sound_speed_gradient_1_s(double altitude_m, std::size_t& hint) const {
  return gradient(altitude_m, Tabulation::kSoundSpeed, hint);
}

AtmosphereState Us76Atmosphere::exact(double altitude_m) {
  const Model& m = model();
  if (!(altitude_m >= kBottom_m) || altitude_m > kTop_m) {
    std::size_t hint = 0;
    return Us76Atmosphere{}.at(altitude_m, hint);  // clamped, NaN or the closed-form exponential
  }
  return m.exact(altitude_m);
}

}  // namespace theo
