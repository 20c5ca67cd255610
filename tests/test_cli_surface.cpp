/// `theo surface` and `theo intersect` end to end on a synthetic sweep file whose burnout
/// quantities are known polynomials of the axes, so every number in the outputs can be checked.
#include <catch2/catch.hpp>

#include "tests/run_theo.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "io/hdf5/hdf5.hpp"

namespace {

namespace fs = std::filesystem;

using theo::test::Run;
using theo::test::run_theo;

// The synthetic sweep (also written by tests/test_plot_surface.py with h5py):
//   u = (duration - 20) / 10, v = (rate - 1) / 0.5, s = start - 8.7, m = (m1 - 1.5e6) / 5e4
//   altitude = 400000 + 20000 (u + v) + 500 u v + 3000 s + 1000 m        [m]
//   speed    = 7670 + 200 (u - v) + 10 s                                   [m/s]
//   fpa      = (u + 0.5 v + 0.02 s) deg                                    [rad in the file]
// At start 8.7 and m1 = 1.5e6 all three meet the targets (400 km, 7670 m/s, 0) at (20 s, 1 deg/s).
const std::vector<double> kM1{1.5e6, 1.55e6}, kM2{6e5}, kStart{7.7, 8.7, 9.7};
std::vector<double> axis(double lo, double hi, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(lo + (hi - lo) * k / (n - 1));
  return v;
}
const std::vector<double> kDuration = axis(10, 30, 11), kRate = axis(0.5, 1.5, 11);

double altitude(double d, double r, double start, double m1) {
  const double u = (d - 20) / 10, v = (r - 1) / 0.5, s = start - 8.7, m = (m1 - 1.5e6) / 5e4;
  return 400000 + 20000 * (u + v) + 500 * u * v + 3000 * s + 1000 * m;
}
double speed(double d, double r, double start) {
  return 7670 + 200 * ((d - 20) / 10 - (r - 1) / 0.5) + 10 * (start - 8.7);
}
double fpa_deg(double d, double r, double start) {
  return (d - 20) / 10 + 0.5 * (r - 1) / 0.5 + 0.02 * (start - 8.7);
}

/// Writes the file; failed cases at (m1 1.5e6, start 8.7): (30, 0.5) ground impact, (10, 1.5)
/// non-finite altitude; the last 5 rows (m1 1.55e6, start 9.7, duration 30) are not written.
void write_sweep(const fs::path& path) {
  using namespace theo::hdf5;
  File f = File::create(path);
  const std::vector<std::pair<std::string, std::pair<std::string, std::vector<double>>>> axes{
      {"vehicle.stage1.propellant_mass_kg", {"kg", kM1}},
      {"vehicle.stage2.propellant_mass_kg", {"kg", kM2}},
      {"pitch.primary.start_s", {"s", kStart}},
      {"pitch.primary.duration_s", {"s", kDuration}},
      {"pitch.primary.rate_deg_s", {"deg/s", kRate}}};
  std::ostringstream grid;
  grid.precision(17);
  {  // groups close before the file does (File::close checks)
    const Group g = Group::create(f, "grid");
    for (const auto& [name, a] : axes) {
      grid << name << " [" << a.first << "]:";
      for (double v : a.second) grid << ' ' << v;
      grid << '\n';
      Dataset::create<double>(g, name, std::span<const double>(a.second), {a.first, "axis"});
    }
  }
  f.set_attribute("grid", std::string_view(grid.str()));
  std::map<std::string, std::vector<double>> real;
  std::vector<std::int8_t> status;
  std::vector<std::int64_t> index;
  std::int64_t k = 0;
  const std::int64_t total = 2 * 1 * 3 * 11 * 11 - 5;
  for (double m1 : kM1) for (double m2 : kM2) for (double st : kStart) for (double d : kDuration) for (double r : kRate) {
    if (k == total) break;
    real["vehicle.stage1.propellant_mass_kg"].push_back(m1);
    real["vehicle.stage2.propellant_mass_kg"].push_back(m2);
    real["pitch.primary.start_s"].push_back(st);
    real["pitch.primary.duration_s"].push_back(d);
    real["pitch.primary.rate_deg_s"].push_back(r);
    const bool here = m1 == 1.5e6 && st == 8.7;
    const bool impact = here && d == 30 && r == 0.5, nan = here && d == 10 && r == 1.5;
    real["altitude_m"].push_back(impact ? 0.0 : nan ? std::nan("") : altitude(d, r, st, m1));
    real["inertial_speed_m_s"].push_back(speed(d, r, st));
    real["inertial_fpa_rad"].push_back(fpa_deg(d, r, st) * M_PI / 180);
    real["target_altitude_m"].push_back(400000);
    real["target_speed_m_s"].push_back(7670);
    status.push_back(impact ? 2 : 0);
    index.push_back(k++);
  }
  {
    const Group cases = Group::create(f, "cases");
    for (const auto& [name, v] : real) Dataset::create<double>(cases, name, std::span<const double>(v), {"", name});
    Dataset::create<std::int8_t>(cases, "status", std::span<const std::int8_t>(status), {"1", "status"});
    Dataset::create<std::int64_t>(cases, "case_index", std::span<const std::int64_t>(index), {"1", "case index"});
  }
  f.close();
}

struct Fixture {
  fs::path dir = fs::temp_directory_path() / ("theo_cli_surface_" + std::to_string(::getpid()));
  fs::path file = dir / "sweep.h5";
  Fixture() {
    fs::create_directories(dir);
    write_sweep(file);
  }
  ~Fixture() { fs::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
};

/// CSV rows (comment lines skipped) as maps column -> text.
std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> out;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (line.back() == ',') cells.push_back("");
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < header.size(); ++k) row[header[k]] = k < cells.size() ? cells[k] : "";
    out.push_back(row);
  }
  return out;
}

const std::string kPlane = " --x pitch.primary.duration_s --y rate_deg_s";

}  // namespace

TEST_CASE("theo surface writes the plane's values, statuses and holes", "[cli][surface]") {
  const Fixture fx;
  const std::string csv = fx.path("plane.csv");
  const Run r = run_theo("surface " + fx.file.string() + kPlane +
                         " --fix vehicle.stage1.propellant_mass_kg=1500000,pitch.primary.start_s=8.7 --csv " + csv);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("missing: 2 (1 failed, 1 non-finite, 0 not in file)"));
  CHECK_THAT(r.output, Catch::Contains("(30, 0.5): status 2 (ground_impact)"));
  CHECK_THAT(r.output, Catch::Contains("(10, 1.5): non-finite result"));
  const auto rows = read_csv(csv);
  REQUIRE(rows.size() == 121);
  for (const auto& row : rows) {
    const double d = std::stod(row.at("x")), rate = std::stod(row.at("y"));
    if (d == 30 && rate == 0.5) {
      CHECK(row.at("status") == "2");
      continue;
    }
    CHECK(row.at("status") == "0");
    if (d == 10 && rate == 1.5) {
      CHECK(row.at("altitude_m").empty());
      continue;
    }
    CHECK(std::stod(row.at("altitude_m")) == Approx(altitude(d, rate, 8.7, 1.5e6)).epsilon(1e-14));
    CHECK(std::stod(row.at("inertial_speed_m_s")) == Approx(speed(d, rate, 8.7)).epsilon(1e-14));
    CHECK(std::stod(row.at("inertial_fpa_deg")) == Approx(fpa_deg(d, rate, 8.7)).margin(1e-12));
  }
}

TEST_CASE("theo surface: a partial file's absent nodes are reported", "[cli][surface]") {
  const Fixture fx;
  const std::string csv = fx.path("partial.csv");
  const Run r = run_theo("surface " + fx.file.string() + kPlane +
                         " --fix vehicle.stage1.propellant_mass_kg=1.55e6 --fix start_s=9.7 --csv " + csv);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("(0 failed, 0 non-finite, 5 not in file)"));
  CHECK_THAT(r.output, Catch::Contains("(30, 1.5): not in file"));
  std::size_t empty = 0;
  for (const auto& row : read_csv(csv)) empty += row.at("status").empty();
  CHECK(empty == 5);
}

TEST_CASE("theo surface / intersect bad planes exit 2 with the available choices", "[cli][surface]") {
  const Fixture fx;
  const std::string f = fx.file.string();
  const auto expect = [](const std::string& arguments, const std::string& message) {
    const Run r = run_theo(arguments);
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains(message));
  };
  expect("surface " + f + kPlane + " --fix pitch.primary.start_s=8.7",
         "axis vehicle.stage1.propellant_mass_kg has 2 values: give --fix "
         "vehicle.stage1.propellant_mass_kg=VALUE (available: 1500000, 1550000)");
  expect("surface " + f + kPlane + " --fix vehicle.stage1.propellant_mass_kg=1500000,start_s=8.2",
         "--fix pitch.primary.start_s=8.2: not a value of the axis (available: 7.7, 8.7, 9.7 s)");
  expect("surface " + f + kPlane + " --fix pitch.secondary.rate_deg_s=1",
         "--fix pitch.secondary.rate_deg_s: no such axis");
  expect("surface " + f + " --x duration --y rate_deg_s", "--x duration: no such axis in");
  expect("surface " + f + " --x propellant_mass_kg --y rate_deg_s", "ambiguous axis");
  expect("surface " + f + kPlane + " --fix duration_s=20", "is a plotted (--x / --y / --group-by) axis");
  expect("surface " + f + kPlane + " --fix start_s", "--fix start_s: expected AXIS=VALUE");
  expect("surface " + f + " --x rate_deg_s --y rate_deg_s", "--x and --y are the same axis");
  expect("intersect " + f + kPlane + " --group-by start_s --fix start_s=8.7,propellant_mass_kg=1",
         "--fix start_s=8.7: pitch.primary.start_s is a plotted");
  expect("intersect " + f + kPlane + " --fix vehicle.stage1.propellant_mass_kg=1500000 --group-by start_s"
         " --altitude-tol 2", "--altitude-tol: value 2 must be in (0, 1)");
  expect("surface " + fx.path("none.h5") + kPlane, "no such file");
  {
    using namespace theo::hdf5;
    File other = File::create(fx.dir / "other.h5");
    other.close();
  }
  expect("surface " + fx.path("other.h5") + kPlane, "not a THEO sweep results file");
}

TEST_CASE("theo intersect: curves lie on the synthetic surfaces, candidate at the common point",
          "[cli][surface][intersect]") {
  const Fixture fx;
  const std::string curves = fx.path("curves.csv"), cands = fx.path("cands.csv");
  const Run r = run_theo("intersect " + fx.file.string() + kPlane +
                         " --group-by pitch.primary.start_s --fix vehicle.stage1.propellant_mass_kg=1500000"
                         " --csv " + curves + " --candidates " + cands);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("tolerances: thesis defaults"));
  CHECK_THAT(r.output, Catch::Contains("group pitch.primary.start_s = 8.7: 121 nodes, 2 missing"));
  CHECK_THAT(r.output, Catch::Contains("missing (30, 0.5): status 2 (ground_impact)"));
  CHECK_THAT(r.output, Catch::Contains("1.00000"));  // exact quadrics: R^2 = 1
  const auto curve_rows = read_csv(curves);
  std::map<std::string, std::size_t> per_quantity;
  for (const auto& row : curve_rows) {
    const double d = std::stod(row.at("x")), rate = std::stod(row.at("y")), st = std::stod(row.at("group"));
    const std::string& q = row.at("quantity");
    ++per_quantity[row.at("group") + " " + q];
    INFO(q << " at (" << d << ", " << rate << "), start " << st);
    CHECK(d >= 10);
    CHECK(d <= 30);
    if (q == "altitude_m") CHECK(std::abs(altitude(d, rate, st, 1.5e6) - 400000) < 1e-6);
    if (q == "inertial_speed_m_s") CHECK(std::abs(speed(d, rate, st) - 7670) < 1e-8);
    if (q == "inertial_fpa_deg") CHECK(std::abs(fpa_deg(d, rate, st)) < 1e-10);
  }
  CHECK(per_quantity.size() == 9);  // 3 groups x 3 quantities
  const auto cand_rows = read_csv(cands);
  bool found = false;
  for (const auto& row : cand_rows) {
    const double d = std::stod(row.at("x")), rate = std::stod(row.at("y")), st = std::stod(row.at("group"));
    CHECK(std::abs(altitude(d, rate, st, 1.5e6) - 400000) <= 2000);
    CHECK(std::abs(speed(d, rate, st) - 7670) <= 0.005 * 7670);
    CHECK(std::abs(fpa_deg(d, rate, st)) <= 0.5);
    CHECK(std::stod(row.at("altitude_m")) == Approx(altitude(d, rate, st, 1.5e6)).epsilon(1e-9));
    if (row.at("group") == "8.7") {
      found = true;
      CHECK(d == Approx(20).margin(1e-6));
      CHECK(rate == Approx(1).margin(1e-7));
      CHECK(std::stod(row.at("normalized_miss")) < 1e-6);
    }
  }
  CHECK(found);
  SECTION("tighter tolerances remove the offset groups' candidates") {
    // Off 8.7 s the three curves meet only approximately (FPA ~ 0.1 deg at the altitude/speed
    // crossing). With 200 m, 3.8 m/s and 0.01 deg no point of those planes is within all three
    // (u + 0.5 v = 0.75 (u + v) + 0.25 (u - v) can move by at most 0.012 deg); only the exact
    // meeting point at 8.7 s remains.
    const Run tight = run_theo("intersect " + fx.file.string() + kPlane +
                               " --group-by start_s --fix stage1.propellant_mass_kg=1.5e6 --fpa-tol-deg 0.01"
                               " --altitude-tol 0.0005 --velocity-tol 0.0005"
                               " --candidates " + cands + " --overwrite");
    REQUIRE(tight.exit_code == 0);
    CHECK_THAT(tight.output, Catch::Contains("overridden on the command line"));
    CHECK_THAT(tight.output, Catch::Contains("no candidate; closest approach"));
    const auto rows = read_csv(cands);
    REQUIRE(rows.size() == 1);
    CHECK(rows[0].at("group") == "8.7");
  }
}
