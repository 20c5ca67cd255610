/// Sweep grids: range_values edge cases (inclusive max within rounding, descending ranges, exact
/// decimals, bad steps), SweepGrid enumeration order and index <-> coordinates round trip, and
/// read_sweep_spec on temporary studies (ranges, lists, single values, aliases, constraint
/// violations, unknown keys, overlapping pitch events, empty axes).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/config_error.hpp"
#include "engine/flight/flight.hpp"
#include "engine/design/design_parameters.hpp"
#include "engine/design/sweep_grid.hpp"
#include "engine/core/units.hpp"
#include "io/study/study.hpp"
#include "io/study/sweep_spec.hpp"

namespace fs = std::filesystem;
using theo::ConfigError;
using theo::range_values;

namespace {

/// The message of the ConfigError `f` throws (fails the test if it does not throw one).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  FAIL("expected a ConfigError");
  return {};
}

/// The number written right after `label` in `text` (e.g. "step = "), parsed back as a double.
double number_after(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  INFO("message: " << text << "\nlabel: " << label);
  REQUIRE(at != std::string::npos);
  const char* begin = text.c_str() + at + label.size();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  REQUIRE(end != begin);
  return v;
}

/// The double nearest the decimal text `s` (strtod rounds correctly).
double dec(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

struct TempDir {
  fs::path dir;
  TempDir() {
    dir = fs::temp_directory_path() / ("theo_sweep_grid_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

/// A study on the validation vehicle with the given [sweep] text (axes etc.).
fs::path write_study(const TempDir& t, const std::string& name, const std::string& sweep) {
  const fs::path p = t.dir / (name + ".toml");
  std::ofstream out(p);
  out << "[study]\nname = \"" << name << "\"\nbase = \"" << THEO_SOURCE_DIR
      << "/studies/validation/validation.toml\"\n\n"
      << sweep;
  REQUIRE(out.good());
  return p;
}

theo::SweepSpec spec_of(const fs::path& study, const std::vector<std::string>& sets = {}) {
  return theo::read_sweep_spec(theo::load_study(study, sets));
}

}  // namespace

TEST_CASE("range_values: inclusive maximum within rounding, exact decimals", "[sweep][grid]") {
  // 0.1 + 0.1 + 0.1 != 0.3 in doubles; the range still ends on 0.3, and every value is the
  // double nearest its decimal.
  const auto a = range_values(0.0, 0.3, 0.1, "a");
  REQUIRE(a.size() == 4);
  CHECK(a[0] == 0.0);
  CHECK(a[1] == 0.1);
  CHECK(a[2] == 0.2);
  CHECK(a[3] == 0.3);

  // Thesis Chapter 5: 7.5 .. 7.8 by 0.1 is four values.
  const auto b = range_values(7.5, 7.8, 0.1, "b");
  REQUIRE(b.size() == 4);
  CHECK(b[0] == 7.5);
  CHECK(b[1] == 7.6);
  CHECK(b[2] == 7.7);
  CHECK(b[3] == 7.8);

  // 0 .. 1 by 0.1: eleven values, the last exactly 1.
  const auto c = range_values(0.0, 1.0, 0.1, "c");
  REQUIRE(c.size() == 11);
  for (std::size_t k = 0; k < c.size(); ++k) {
    std::ostringstream os;
    os << "0." << k;
    CHECK(c[k] == (k == 10 ? 1.0 : dec(os.str())));
  }

  // A maximum that is not on the grid is not reached: 0, 0.3, 0.6, 0.9.
  const auto d = range_values(0.0, 1.0, 0.3, "d");
  REQUIRE(d.size() == 4);
  CHECK(d.back() == 0.9);

  // Integers and large decimals (Table 2.4 propellant axes).
  const auto e = range_values(300000.0, 1000000.0, 50000.0, "e");
  REQUIRE(e.size() == 15);
  for (std::size_t k = 0; k < e.size(); ++k) CHECK(e[k] == 300000.0 + 50000.0 * double(k));
  const auto f = range_values(8.7, 18.7, 1.0, "f");
  REQUIRE(f.size() == 11);
  for (std::size_t k = 0; k < f.size(); ++k) CHECK(f[k] == dec(std::to_string(8 + k) + ".7"));
}

TEST_CASE("range_values: descending ranges take a negative step", "[sweep][grid]") {
  // Table 2.4 pitch rate: -0.21 .. -0.47 by -0.01 is 27 values (the thesis prints 25).
  const auto r = range_values(-0.21, -0.47, -0.01, "rate");
  REQUIRE(r.size() == 27);
  CHECK(r.front() == -0.21);
  CHECK(r.back() == -0.47);
  for (std::size_t k = 0; k < r.size(); ++k) {
    INFO("k = " << k);
    CHECK(r[k] == dec("-0." + std::to_string(21 + k)));
  }
  // The header's example: -0.35 - 2 * 0.05 is the double nearest -0.45.
  const auto s = range_values(-0.35, -0.45, -0.05, "s");
  REQUIRE(s.size() == 3);
  CHECK(s[1] == -0.40);
  CHECK(s[2] == -0.45);
  CHECK(s[2] != -0.35 - 2 * 0.05);  // (the naive value is a different double)
  // Bundled study's 4th secondary rate: -0.13 .. -0.19 by -0.01.
  const auto t = range_values(-0.13, -0.19, -0.01, "t");
  REQUIRE(t.size() == 7);
  for (std::size_t k = 0; k < t.size(); ++k) CHECK(t[k] == dec("-0.1" + std::to_string(3 + k)));
}

TEST_CASE("range_values: values that are not short decimals start exactly at min", "[sweep][grid]") {
  // min and step with no short decimal form: the values are min + k step (no decimal
  // "snapping" that would move the first value off min), and the maximum is landed on.
  const double third = 1.0 / 3.0;
  const auto a = range_values(third, 1.0, third, "a");
  REQUIRE(a.size() == 3);
  CHECK(a.front() == third);
  CHECK(a[1] == third + third);
  CHECK(a.back() == 1.0);
  // A 13-digit decimal is still min exactly.
  const double m = 0.1234567891234;
  const auto b = range_values(m, m + 2.0, 1.0, "b");
  REQUIRE(b.size() == 3);
  CHECK(b.front() == m);
  // pi-scaled range: first value is min.
  const auto c = range_values(std::numbers::pi, 2 * std::numbers::pi, std::numbers::pi / 4, "c");
  REQUIRE(c.size() == 5);
  CHECK(c.front() == std::numbers::pi);
  CHECK(c.back() == 2 * std::numbers::pi);
}

TEST_CASE("range_values: min == max and bad steps", "[sweep][grid]") {
  CHECK(range_values(5.5, 5.5, 1.0, "x") == std::vector<double>{5.5});
  CHECK(range_values(-0.3, -0.3, -0.01, "x") == std::vector<double>{-0.3});

  // Step pointing away from max: the error names the key, the step and max (values that read
  // back as the given doubles) and the sign to use.
  {
    const std::string e = error_of([] { range_values(1.0, 2.0, -0.5, "study.toml: sweep.axes.k"); });
    CHECK_THAT(e, Catch::StartsWith("study.toml: sweep.axes.k: "));
    CHECK(number_after(e, "step = ") == -0.5);
    CHECK(number_after(e, "max = ") == 2.0);
    CHECK(number_after(e, "use step = ") == 0.5);
  }
  {
    const std::string e = error_of([] { range_values(-0.21, -0.47, 0.01, "rate"); });
    CHECK(number_after(e, "step = ") == 0.01);
    CHECK(number_after(e, "max = ") == -0.47);
    CHECK(number_after(e, "use step = ") == -0.01);
  }
  {
    // A small step: its text must still identify it (not "0.000000").
    const std::string e = error_of([] { range_values(0.0, -1.0, 2.5e-7, "tiny"); });
    CHECK(number_after(e, "step = ") == 2.5e-7);
    CHECK(number_after(e, "max = ") == -1.0);
  }
  for (const double bad : {0.0, -0.0, std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    INFO("step " << bad);
    const std::string e = error_of([bad] { range_values(0.0, 1.0, bad, "k"); });
    CHECK_THAT(e, Catch::StartsWith("k: step"));
    CHECK_THAT(e, Catch::Contains("finite and non-zero"));
  }
  CHECK_THAT(error_of([] { range_values(0.0, std::numeric_limits<double>::infinity(), 1.0, "k"); }),
             Catch::Contains("finite"));
  CHECK_THAT(error_of([] { range_values(std::nan(""), 1.0, 1.0, "k"); }), Catch::Contains("finite"));
  CHECK_THAT(error_of([] { range_values(0.0, 1e6, 1e-6, "k"); }), Catch::Contains("at most 1000000 per axis"));
}

TEST_CASE("SweepGrid: first axis outermost, product count, index round trip", "[sweep][grid]") {
  using theo::SweepAxis;
  const theo::SweepGrid g({SweepAxis{"a", "s", {1, 2, 3}}, SweepAxis{"b", "kg", {10, 20}},
                           SweepAxis{"c", "1", {-1, -2, -3, -4}}});
  REQUIRE(g.case_count() == 24);
  // Nested loops, first axis outermost, last fastest.
  std::uint64_t index = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 2; ++j) {
      for (std::size_t k = 0; k < 4; ++k, ++index) {
        INFO("index " << index);
        CHECK(g.coordinates(index) == std::vector<std::size_t>{i, j, k});
        CHECK(g.values(index) == std::vector<double>{double(i + 1), double(10 * (j + 1)), -double(k + 1)});
      }
    }
  }
  CHECK(g.describe().find("cases: 24") != std::string::npos);

  // Random indices of a big grid: coordinates -> index reproduces the index; values match.
  std::vector<SweepAxis> axes;
  const std::vector<std::size_t> sizes = {11, 12, 27, 15, 13};
  std::uint64_t product = 1;
  for (std::size_t a = 0; a < sizes.size(); ++a) {
    SweepAxis ax{"axis" + std::to_string(a), "1", {}};
    for (std::size_t v = 0; v < sizes[a]; ++v) ax.values.push_back(100.0 * double(a) + double(v) * 0.5);
    axes.push_back(ax);
    product *= sizes[a];
  }
  const theo::SweepGrid big(axes);
  REQUIRE(big.case_count() == 694980);
  REQUIRE(big.case_count() == product);
  std::mt19937_64 rng(12345);
  for (int trial = 0; trial < 2000; ++trial) {
    const std::uint64_t i = rng() % product;
    const auto c = big.coordinates(i);
    const auto v = big.values(i);
    std::uint64_t back = 0;
    for (std::size_t a = 0; a < sizes.size(); ++a) {
      REQUIRE(c[a] < sizes[a]);
      back = back * sizes[a] + c[a];
      REQUIRE(v[a] == axes[a].values[c[a]]);
    }
    REQUIRE(back == i);
  }
  CHECK(big.coordinates(0) == std::vector<std::size_t>(5, 0));
  CHECK(big.coordinates(product - 1) == std::vector<std::size_t>{10, 11, 26, 14, 12});
  CHECK(big.coordinates(1) == std::vector<std::size_t>{0, 0, 0, 0, 1});
  CHECK(big.coordinates(13) == std::vector<std::size_t>{0, 0, 0, 1, 0});

  // An axis without values is an error; no axes is one case.
  CHECK_THAT(error_of([] { theo::SweepGrid({SweepAxis{"empty", "s", {}}}); }), Catch::Contains("empty"));
  CHECK(theo::SweepGrid(std::vector<SweepAxis>{}).case_count() == 1);
}

TEST_CASE("read_sweep_spec: ranges, lists, single values and aliases", "[sweep][grid][spec]") {
  TempDir t;
  const fs::path p = write_study(t, "spec_ok", R"([sweep]
case_limit = 1234
[sweep.axes]
pitch_rate_deg_s = { min = -0.38, max = -0.40, step = -0.01 }
"vehicle.boosters.count" = { values = [2, 3] }
stage2_propellant_kg = 450000.0
pitch_start_s = { values = [9.5, 8.7] }
"pitch.secondary[3].rate_deg_s" = { min = -0.13, max = -0.14, step = -0.01 }
)");
  const theo::SweepSpec s = spec_of(p);
  CHECK(s.case_limit == 1234);
  const auto& ax = s.grid().axes();
  REQUIRE(ax.size() == 5);
  // Axes in file order, named by their study key paths (aliases resolved).
  CHECK(ax[0].name == "pitch.primary.rate_deg_s");
  CHECK(ax[1].name == "vehicle.boosters.count");
  CHECK(ax[2].name == "vehicle.stage2.propellant_mass_kg");
  CHECK(ax[3].name == "pitch.primary.start_s");
  CHECK(ax[4].name == "pitch.secondary[3].rate_deg_s");
  CHECK(ax[0].units == "deg/s");
  CHECK(ax[2].units == "kg");
  CHECK(ax[0].values == std::vector<double>{-0.38, -0.39, -0.40});
  CHECK(ax[1].values == std::vector<double>{2, 3});
  CHECK(ax[2].values == std::vector<double>{450000.0});
  CHECK(ax[3].values == std::vector<double>{9.5, 8.7});  // list order kept
  CHECK(ax[4].values == std::vector<double>{-0.13, -0.14});
  CHECK(s.grid().case_count() == 3 * 2 * 1 * 2 * 2);

  // The configurer sets the aliased fields absolutely; check against the study loaded with the
  // same values as --set.
  const theo::Study base = theo::load_study(p);
  const std::uint64_t idx = s.grid().case_count() - 1;  // last case: -0.40, 3, 450000, 8.7, -0.14
  REQUIRE(s.grid().values(idx) == std::vector<double>{-0.40, 3, 450000.0, 8.7, -0.14});
  theo::FlightConfig cfg = base.flight;
  s.space.configure(cfg, s.grid().values(0));  // configs are reused: set another case first
  s.space.configure(cfg, s.grid().values(idx));
  const theo::Study direct = theo::load_study(
      p, {"pitch.primary.rate_deg_s=-0.40", "vehicle.boosters.count=3", "vehicle.stage2.propellant_mass_kg=450000.0",
          "pitch.primary.start_s=8.7", "pitch.secondary[3].rate_deg_s=-0.14"});
  CHECK(cfg.pitch.primary.rate_rad_s == direct.flight.pitch.primary.rate_rad_s);
  CHECK(cfg.pitch.primary.start_s == direct.flight.pitch.primary.start_s);
  CHECK(cfg.pitch.secondary[3].rate_rad_s == direct.flight.pitch.secondary[3].rate_rad_s);
  CHECK(cfg.vehicle.boosters->count == 3);
  // The flights agree bitwise.
  const theo::FlightResult a = theo::fly(cfg), b = theo::fly(direct.flight);
  CHECK(std::memcmp(&a.altitude_m, &b.altitude_m, sizeof(double)) == 0);
  CHECK(std::memcmp(&a.inertial_speed_m_s, &b.inertial_speed_m_s, sizeof(double)) == 0);
  CHECK(std::memcmp(&a.glow_kg, &b.glow_kg, sizeof(double)) == 0);

  // --set can replace an axis (the documented way to shrink Table 2.4).
  const theo::SweepSpec s2 = spec_of(p, {"sweep.axes.pitch_rate_deg_s={values=[-0.41]}"});
  CHECK(s2.grid().axes()[0].values == std::vector<double>{-0.41});
  CHECK(s2.grid().case_count() == 8);
}

TEST_CASE("read_sweep_spec: unknown keys and constraint violations", "[sweep][grid][spec]") {
  TempDir t;
  const auto err = [&](const std::string& name, const std::string& axes) {
    const fs::path p = write_study(t, name, "[sweep]\n[sweep.axes]\n" + axes + "\n");
    return error_of([&] { spec_of(p); });
  };

  {
    const std::string e = err("unknown", "\"vehicle.stage1.colour\" = { values = [1, 2] }");
    CHECK_THAT(e, Catch::Contains("unknown.toml"));
    CHECK_THAT(e, Catch::Contains("sweep.axes.vehicle.stage1.colour"));
    CHECK_THAT(e, Catch::Contains("not a design parameter"));
    for (const std::string& p : theo::design_parameter_list()) CHECK_THAT(e, Catch::Contains(p));
    CHECK_THAT(e, Catch::Contains("pitch_start_s"));
    CHECK_THAT(e, Catch::Contains("stage2_propellant_kg"));
  }
  {
    const std::string e = err("count0", "\"vehicle.boosters.count\" = { values = [2, 0] }");
    CHECK_THAT(e, Catch::Contains("sweep.axes.vehicle.boosters.count"));
    CHECK_THAT(e, Catch::Contains(">= 1"));
    CHECK(number_after(e, "value ") == 0.0);
  }
  {
    const std::string e = err("prop", "stage1_propellant_kg = { values = [850000.0, -1.0] }");
    CHECK_THAT(e, Catch::Contains("sweep.axes.stage1_propellant_kg"));
    CHECK_THAT(e, Catch::Contains("> 0"));
    CHECK(number_after(e, "value ") == -1.0);
  }
  {
    // A tiny negative value must be named so it can be found (not "-0.000000").
    const std::string e = err("prop_tiny", "stage2_propellant_kg = { values = [-1e-9] }");
    CHECK_THAT(e, Catch::Contains("> 0"));
    CHECK(number_after(e, "value ") == -1e-9);
  }
  {
    const std::string e = err("engines", "\"vehicle.stage2.engine_count\" = { values = [3, 2.5] }");
    CHECK_THAT(e, Catch::Contains("sweep.axes.vehicle.stage2.engine_count"));
    CHECK_THAT(e, Catch::Contains("integer"));
    CHECK(number_after(e, "value ") == 2.5);
  }
  {
    const std::string e = err("throttle", "\"vehicle.stage1.throttle\" = { min = 1.0, max = 1.3, step = 0.1 }");
    CHECK_THAT(e, Catch::Contains("in (0, 1.2]"));
    CHECK(number_after(e, "value ") == 1.3);
  }
  {
    const std::string e = err("azimuth", "\"launch_site.azimuth_deg\" = 360.0");
    CHECK_THAT(e, Catch::Contains("in [0, 360)"));
  }
  {
    const std::string e = err("duration", "pitch_length_s = { values = [0.0] }");
    CHECK_THAT(e, Catch::Contains("sweep.axes.pitch_length_s"));
    CHECK_THAT(e, Catch::Contains("> 0"));
  }
  {
    const std::string e = err("secondary9", "\"pitch.secondary[9].rate_deg_s\" = -0.1");
    CHECK_THAT(e, Catch::Contains("secondary pitch events"));
  }
  {
    const std::string e = err("away", "pitch_rate_deg_s = { min = -0.21, max = -0.47, step = 0.01 }");
    CHECK_THAT(e, Catch::Contains("sweep.axes.pitch_rate_deg_s"));
    CHECK_THAT(e, Catch::Contains("points away"));
  }
  {
    const std::string e = err("emptylist", "pitch_rate_deg_s = { values = [] }");
    CHECK_THAT(e, Catch::Contains("non-empty"));
  }
  {
    const std::string e = err("strings", "pitch_rate_deg_s = { values = [\"a\"] }");
    CHECK_THAT(e, Catch::Contains("finite number"));
  }
  {
    const std::string e = err("extra", "pitch_rate_deg_s = { min = -0.2, max = -0.3, step = -0.1, stpe = 1 }");
    CHECK_THAT(e, Catch::Contains("stpe"));
  }
  {
    // An alias and its key path name the same parameter: one would silently override the other
    // (the file would record values that were not flown).
    const std::string e = err("dup", "pitch_rate_deg_s = -0.4\n\"pitch.primary.rate_deg_s\" = -0.41");
    CHECK_THAT(e, Catch::Contains("duplicate axis"));
    CHECK_THAT(e, Catch::Contains("pitch.primary.rate_deg_s"));
  }
}

TEST_CASE("read_sweep_spec: pitch axes whose case count exceeds 64 bits are refused, not wrapped",
          "[sweep][grid][spec]") {
  TempDir t;
  // 4295 x 2577 x 4566 x 3272 x 668 x 167 = 2^64 + 6464: a 64-bit product wraps to 6464, whose
  // first combinations (the last axis varies fastest) include a primary event of 100 s from 8.7 s
  // overlapping secondary[0] at 108 s. The pitch check must see the true size (beyond its 5e6
  // cap) and the grid refuse the count, naming the file and every axis size.
  const fs::path p = write_study(t, "huge", R"([sweep]
[sweep.axes]
"pitch.secondary[0].rate_deg_s" = { min = 0.0, max = 0.4294, step = 0.0001 }
"pitch.secondary[1].rate_deg_s" = { min = 0.0, max = 0.2576, step = 0.0001 }
"pitch.secondary[2].rate_deg_s" = { min = 0.0, max = 0.4565, step = 0.0001 }
"pitch.secondary[3].rate_deg_s" = { min = 0.0, max = 0.3271, step = 0.0001 }
"pitch.primary.rate_deg_s" = { min = -0.667, max = 0.0, step = 0.001 }
"pitch.primary.duration_s" = { min = 1.0, max = 167.0, step = 1.0 }
)");
  const std::string e = error_of([&] { spec_of(p); });
  CHECK_THAT(e, Catch::StartsWith((t.dir / "huge.toml").string() + ": sweep.axes: sweep grid: "
                                  "4295 x 2577 x 4566 x 3272 x 668 x 167 cases is more than 2^64 - 1"));
  CHECK_THAT(e, !Catch::Contains("overlap"));
}

TEST_CASE("read_sweep_spec: overlapping pitch events and empty axes", "[sweep][grid][spec]") {
  TempDir t;
  // Validation pitch program: primary starts 8.7 s; secondary[0] starts 108 s; secondary[1]
  // 133 s. A primary duration of 100 s ends at 108.7 > 108: only the combination (start 8.7,
  // length 100) overlaps; (start 7.0, length 100) ends at 107 and is fine.
  {
    const fs::path p = write_study(t, "overlap", R"([sweep]
[sweep.axes]
pitch_start_s = { values = [7.0, 8.7] }
pitch_length_s = { values = [13.5, 100.0] }
)");
    const std::string e = error_of([&] { spec_of(p); });
    CHECK_THAT(e, Catch::Contains("overlap"));
    CHECK(number_after(e, "pitch.primary.start_s = ") == 8.7);
    CHECK(number_after(e, "pitch.primary.duration_s = ") == 100.0);
  }
  {
    const fs::path p = write_study(t, "no_overlap", R"([sweep]
[sweep.axes]
pitch_start_s = { values = [7.0, 8.0] }
pitch_length_s = { values = [13.5, 100.0] }
)");
    CHECK(spec_of(p).grid().case_count() == 4);
  }
  {
    // Secondary events overlapping each other: secondary[0] 108 + 30 > 133.
    const fs::path p = write_study(t, "overlap2", R"([sweep]
[sweep.axes]
"pitch.secondary[0].duration_s" = { values = [25.0, 30.0] }
)");
    CHECK_THAT(error_of([&] { spec_of(p); }), Catch::Contains("overlap"));
  }
  {
    const fs::path p = write_study(t, "empty", "[sweep]\n[sweep.axes]\n");
    const std::string e = error_of([&] { spec_of(p); });
    CHECK_THAT(e, Catch::Contains("empty.toml"));
    CHECK_THAT(e, Catch::Contains("sweep.axes: no axes"));  // the section's path, no trailing dot
  }
  {
    const fs::path p = write_study(t, "noaxes", "[sweep]\ncase_limit = 10\n");
    CHECK_THAT(error_of([&] { spec_of(p); }), Catch::Contains("axes"));
  }
  {
    const fs::path p = write_study(t, "nosweep", "");
    CHECK_THAT(error_of([&] { spec_of(p); }), Catch::Contains("[sweep]"));
  }
  {
    const fs::path p = write_study(t, "limit0", "[sweep]\ncase_limit = 0\n[sweep.axes]\npitch_start_s = 8.7\n");
    CHECK_THAT(error_of([&] { spec_of(p); }), Catch::Contains("case_limit"));
  }
}

TEST_CASE("read_sweep_spec: a chained secondary event moves with the event before it", "[sweep][grid][spec]") {
  TempDir t;
  // The validation program (Table 2.3) with secondary[1..3] chained at no gap: the same flight.
  const std::string chained = R"([pitch]
secondary = [
  { start_s = 108.0, duration_s = 25.0, rate_deg_s = 0.0117503 },
  { start_after_s = 0.0, duration_s = 50.0, rate_deg_s = -0.0116578 },
  { start_after_s = 0.0, duration_s = 75.0, rate_deg_s = -0.0915362 },
  { start_after_s = 0.0, duration_s = 237.0, rate_deg_s = -0.164918 },
]
)";
  const fs::path plain_p = write_study(t, "plain", "");
  const fs::path chained_p = write_study(t, "chained", chained);
  const theo::Study plain = theo::load_study(plain_p, {});
  const theo::Study chain = theo::load_study(chained_p, {});
  const auto resolved = chain.flight.pitch.resolved();
  REQUIRE(resolved.size() == 5);
  CHECK(resolved[2].start_s == 133.0);
  CHECK(resolved[4].start_s == 258.0);
  const theo::FlightResult a = theo::fly(plain.flight), b = theo::fly(chain.flight);
  CHECK(a.altitude_m == b.altitude_m);
  CHECK(a.inertial_speed_m_s == b.inertial_speed_m_s);

  // Lengthening secondary[0] overlaps secondary[1] when it starts at a time, and moves it when chained.
  const std::string axis = "[sweep]\n[sweep.axes]\n\"pitch.secondary[0].duration_s\" = { values = [25.0, 30.0] }\n";
  CHECK_THAT(error_of([&] { spec_of(write_study(t, "fixed_axis", axis)); }), Catch::Contains("overlap"));
  const fs::path chained_axis = write_study(t, "chained_axis", chained + axis);
  const theo::SweepSpec spec = spec_of(chained_axis);
  REQUIRE(spec.grid().case_count() == 2);
  const theo::FlightConfig longer = spec.space.case_config(chain.flight, 1);
  CHECK(longer.pitch.resolved()[2].start_s == 138.0);
  CHECK(longer.pitch.resolved()[4].start_s == 263.0);

  // A chained event's start is its gap: start_s is not its design key, start_after_s is.
  const std::string e = error_of([&] {
    spec_of(write_study(t, "start_axis", chained + "[sweep]\n[sweep.axes]\n\"pitch.secondary[1].start_s\" = 140.0\n"));
  });
  CHECK_THAT(e, Catch::Contains("pitch.secondary[1] is chained (start_after_s)"));
  const fs::path gap_axis = write_study(
      t, "gap_axis", chained + "[sweep]\n[sweep.axes]\n\"pitch.secondary[1].start_after_s\" = { values = [0.0, 5.0] }\n");
  CHECK(spec_of(gap_axis).space.case_config(chain.flight, 1).pitch.resolved()[2].start_s == 138.0);
  // After an event that runs until burnout nothing can be chained.
  const std::string after_open = R"([pitch]
secondary = [
  { start_s = 108.0, until_burnout = true, rate_deg_s = -0.1 },
  { start_after_s = 0.0, duration_s = 50.0, rate_deg_s = -0.0116578 },
]
)";
  CHECK_THAT(error_of([&] { theo::load_study(write_study(t, "after_open", after_open), {}); }),
             Catch::Contains("pitch.secondary[1].start_after_s"));
}
