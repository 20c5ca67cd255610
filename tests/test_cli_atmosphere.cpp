/// `theo atmosphere`: exit codes, the altitude grid, and JSON values equal to the library's.
#include <sys/wait.h>

#include <catch2/catch.hpp>

#include "tests/run_theo.hpp"
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/models/atmosphere_us76.hpp"
#include "io/study/atmosphere_csv.hpp"

namespace {

using theo::test::Run;

Run theo_atmosphere(const std::string& args) { return theo::test::run_theo("atmosphere " + args); }

/// Every number following `"key": ` in `json`, in order.
std::vector<double> json_values(const std::string& json, const std::string& key) {
  std::vector<double> values;
  const std::string tag = "\"" + key + "\": ";
  for (auto at = json.find(tag); at != std::string::npos; at = json.find(tag, at + 1)) {
    values.push_back(std::strtod(json.c_str() + at + tag.size(), nullptr));
  }
  return values;
}

}  // namespace

TEST_CASE("cli atmosphere: JSON values equal Us76Atmosphere::at, MAX included") {
  const Run r = theo_atmosphere("--altitude 0:120000:7500 --json");
  REQUIRE(r.exit_code == 0);
  const auto z = json_values(r.output, "altitude_m");
  REQUIRE(z.size() == 17);  // 0, 7.5, ..., 120 km
  const auto t = json_values(r.output, "temperature_K");
  const auto p = json_values(r.output, "pressure_Pa");
  const auto rho = json_values(r.output, "density_kg_m3");
  const auto a = json_values(r.output, "speed_of_sound_m_s");
  REQUIRE((t.size() == z.size() && p.size() == z.size() && rho.size() == z.size() && a.size() == z.size()));
  for (std::size_t i = 0; i < z.size(); ++i) {
    CHECK(z[i] == 7500.0 * static_cast<double>(i));
    const auto s = theo::Us76Atmosphere{}.at(z[i]);
    CHECK(t[i] == s.temperature_k);  // %.17g round-trips exactly
    CHECK(p[i] == s.pressure_pa);
    CHECK(rho[i] == s.density_kg_m3);
    CHECK(a[i] == s.speed_of_sound_m_s);
  }
  // MAX is reached within rounding: (0.3 - 0) / 0.1 = 2.9999999999999996 still gives 4 rows.
  CHECK(json_values(theo_atmosphere("--altitude 0:0.3:0.1 --json").output, "altitude_m").size() == 4);
  CHECK(json_values(theo_atmosphere("--altitude 0:1000:300 --json").output, "altitude_m").size() == 4);
}

TEST_CASE("cli atmosphere: single altitude and the text table with units") {
  const Run one = theo_atmosphere("--altitude 11000 --json");
  REQUIRE(one.exit_code == 0);
  const auto p = json_values(one.output, "pressure_Pa");
  REQUIRE(p.size() == 1);
  CHECK(p[0] == theo::Us76Atmosphere{}.at(11000.0).pressure_pa);
  const Run text = theo_atmosphere("--altitude -5000:5000:2500");
  REQUIRE(text.exit_code == 0);
  for (const char* column : {"altitude_m", "temperature_K", "pressure_Pa", "density_kg_m3", "speed_of_sound_m_s"}) {
    CHECK(text.output.find(column) != std::string::npos);
  }
  std::size_t lines = 0;
  for (const char c : text.output) lines += (c == '\n');
  CHECK(lines == 1 + 5);
  CHECK(text.output.find("288.1500") != std::string::npos);  // sea-level T, Table I
}

TEST_CASE("cli atmosphere: --table uses the tabular model") {
  const std::string file = THEO_SOURCE_DIR "/studies/atmosphere/us76_1976.csv";
  const Run r = theo_atmosphere("--altitude 500:2500:1000 --json --table " + file);
  REQUIRE(r.exit_code == 0);
  const auto rho = json_values(r.output, "density_kg_m3");
  REQUIRE(rho.size() == 3);
  const auto table = theo::read_table_atmosphere(file);
  std::size_t hint = 0;
  CHECK(rho[0] == table.at(500.0, hint).density_kg_m3);
  CHECK(rho[2] == table.at(2500.0, hint).density_kg_m3);
  CHECK(rho[0] != theo::Us76Atmosphere{}.at(500.0).density_kg_m3);  // interpolated, not analytic
}

TEST_CASE("cli atmosphere: bad input exits 2 with a precise message") {
  struct Case {
    const char* args;
    const char* message;
  };
  const Case cases[] = {
      {"--altitude 0:1000:0", "STEP must be > 0"},
      {"--altitude 0:1000:-5", "STEP must be > 0"},
      {"--altitude 1000:0:10", "MIN must be <= MAX"},
      {"--altitude abc", "value 'abc' is not a finite number"},
      {"--altitude 0:1e400:1", "MAX '1e400' is not a finite number"},
      {"--altitude 0:1:nan", "STEP 'nan' is not a finite number"},
      {"--altitude 0:1000", "expected MIN:MAX:STEP or a single altitude"},
      {"--altitude 0:1e9:1e-3", "expected at most 10000000"},
      {"--altitude 0 --table /nonexistent/atm.csv", "/nonexistent/atm.csv: cannot read table: does not exist"},
      {"--altitude 0 --json --csv", "excludes"},
      {"", "--altitude is required"},
  };
  for (const auto& c : cases) {
    const Run r = theo_atmosphere(c.args);
    INFO("args: " << c.args << "\noutput: " << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(c.message) != std::string::npos);
  }
}
