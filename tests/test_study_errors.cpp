/// `theo fly` on bad study files: each variant of studies/validation/validation.toml carries one
/// error; the run must exit 2, name the file, the key path, the value and what was expected on
/// stderr, and write no output file. Plus the success path (exit 0, an HDF5 history with an
/// increasing /flight/time_s, --json with the burnout status) and --set.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/hdf5/hdf5.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  REQUIRE(out.good());
}

/// `text` with the first occurrence of `from` replaced by `to`; the pattern must be there.
std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  INFO("pattern: " << from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/// A scratch copy of the validation study: its CSVs copied next to it, catalog paths absolute.
struct Scratch {
  fs::path dir;
  std::string study_text;
  Scratch() {
    dir = fs::temp_directory_path() / ("theo_study_errors_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path src = fs::path(THEO_SOURCE_DIR) / "studies" / "validation";
    for (const char* csv : {"drag_cd_vs_mach.csv", "lift_cl_alpha_vs_mach.csv"}) {
      fs::copy_file(src / csv, dir / csv, fs::copy_options::overwrite_existing);
    }
    const std::string catalog = (fs::path(THEO_SOURCE_DIR) / "studies" / "catalog").string();
    study_text = read_text(src / "validation.toml");
    study_text = with(study_text, "\"../catalog/engines.toml\"", "\"" + catalog + "/engines.toml\"");
    study_text = with(study_text, "\"../catalog/boosters.toml\"", "\"" + catalog + "/boosters.toml\"");
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

struct Run {
  int exit_code;
  std::string out, err;
};

Run theo_fly(const Scratch& s, const fs::path& study, const std::string& extra = "") {
  const fs::path out = s.dir / "stdout.txt", err = s.dir / "stderr.txt";
  const std::string cmd = std::string(THEO_BINARY) + " fly '" + study.string() + "' " + extra + " >'" +
                          out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

/// Writes `text` as `<name>.toml`, flies it with -o, and checks the error contract.
void expect_error(const Scratch& s, const std::string& name, const std::string& text,
                  const std::vector<std::string>& fragments, const std::string& extra = "") {
  const fs::path study = s.dir / (name + ".toml");
  const fs::path h5 = s.dir / (name + ".h5");
  write_text(study, text);
  const Run r = theo_fly(s, study, "-o '" + h5.string() + "' " + extra);
  INFO("case " << name << "\nstderr: " << r.err);
  CHECK(r.exit_code == 2);
  for (const auto& f : fragments) CHECK(r.err.find(f) != std::string::npos);
  CHECK(r.err.find("theo: error: ") == 0);  // one diagnosed error, not an internal one
  CHECK_FALSE(fs::exists(h5));
}

/// 1-based line number of the first line of `text` containing `pattern`.
int line_of(const std::string& text, const std::string& pattern) {
  const auto at = text.find(pattern);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

}  // namespace

TEST_CASE("study errors: bad values, keys and types are reported precisely", "[study]") {
  const Scratch s;
  const std::string& t = s.study_text;
  const auto file = [&](const std::string& name) { return (s.dir / (name + ".toml")).string(); };

  expect_error(s, "negative_mass", with(t, "propellant_mass_kg = 850000.0", "propellant_mass_kg = -5"),
               {file("negative_mass"), "vehicle.stage1.propellant_mass_kg = -5: must be > 0"});
  expect_error(s, "unknown_key", with(t, "relative_tolerance =", "relative_tolerence ="),
               {file("unknown_key"), "integrator.relative_tolerence: unknown key"});
  expect_error(s, "missing_key", with(t, "payload_mass_kg = 133568.0", ""),
               {file("missing_key"), "vehicle.payload_mass_kg: missing (required)"});
  expect_error(s, "wrong_type", with(t, "count = 2", "count = \"two\""),
               {file("wrong_type"), "vehicle.boosters.count = \"two\": expected an integer"});
  expect_error(s, "wrong_type_number", with(t, "core_diameter_m = 10.0", "core_diameter_m = \"10\""),
               {file("wrong_type_number"), "vehicle.core_diameter_m = \"10\": expected a number"});
  expect_error(s, "unknown_engine", with(t, "engine = \"F-1A (validation)\"", "engine = \"F-1B\""),
               {file("unknown_engine"), "vehicle.stage1.engine = \"F-1B\": not in the engine catalog",
                "engines.toml"});
  expect_error(s, "unknown_motor", with(t, "motor = \"RSRM\"", "motor = \"RSRM-X\""),
               {file("unknown_motor"), "vehicle.boosters.motor = \"RSRM-X\": not in the booster catalog"});
  expect_error(s, "both_inert",
               with(t, "inert_mass_kg = 124852.0", "inert_mass_kg = 124852.0\ninert_fraction = 0.1"),
               {file("both_inert"), "vehicle.stage1.inert_mass_kg",
                "give exactly one of inert_mass_kg or inert_fraction"});
  expect_error(s, "out_of_range", with(t, "azimuth_deg = 90.0", "azimuth_deg = 360.0"),
               {file("out_of_range"), "launch_site.azimuth_deg = 360.0: must be in [0, 360)"});
  expect_error(s, "bad_choice", with(t, "gravity = \"j2\"", "gravity = \"j3\""),
               {file("bad_choice"), "planet.gravity = \"j3\": expected one of"});
  // Ranges the configuration types state in their validate() (engine/models/mission.hpp).
  expect_error(s, "bad_latitude", with(t, "geocentric_latitude_deg = 28.4459", "geocentric_latitude_deg = 128.4459"),
               {file("bad_latitude"), "launch_site.geocentric_latitude_deg = 128.4459: must be in [-90, 90] deg"});
  expect_error(s, "bad_limit", with(t, "[integrator]", "[limits]\nmax_q_alpha_deg_psf = -4800.0\n\n[integrator]"),
               {file("bad_limit"), "limits.max_q_alpha_deg_psf = -4800.0: must be > 0"});
  expect_error(s, "bad_tolerance", with(t, "[integrator]", "[tolerances]\nflight_path_angle_deg = 0.0\n\n[integrator]"),
               {file("bad_tolerance"), "tolerances.flight_path_angle_deg = 0.0: must be in (0, 90] deg"});
}

TEST_CASE("study errors: overlapping pitch events and malformed TOML", "[study]") {
  const Scratch s;
  const std::string& t = s.study_text;
  // Secondary event 0 runs 108-133 s; event 1 moved to start at 120 s overlaps it.
  expect_error(s, "overlap", with(t, "{ start_s = 133.0, duration_s = 50.0", "{ start_s = 120.0, duration_s = 50.0"),
               {(s.dir / "overlap.toml").string(), "pitch.secondary[1].start_s = 120", "pitch.secondary[0]",
                "133", "events may not overlap"});
  // Malformed TOML: a doubled '='. toml++ reports line:column of the offending character; the
  // line is where we put it, the column that of the second '=' (1-based: "count = =" -> 9).
  const std::string bad = with(t, "count = 2", "count = = 2");
  const int line = line_of(bad, "count = = 2");
  expect_error(s, "malformed", bad, {(s.dir / "malformed.toml").string() + ":" + std::to_string(line) + ":9: "});
}

TEST_CASE("study errors: bad CSV tables", "[study]") {
  const Scratch s;
  const std::string& t = s.study_text;
  const std::string drag = read_text(s.dir / "drag_cd_vs_mach.csv");
  const auto use_drag = [&](const std::string& name, const std::string& csv) {
    write_text(s.dir / (name + ".csv"), csv);
    return with(t, "drag_table = \"drag_cd_vs_mach.csv\"", "drag_table = \"" + name + ".csv\"");
  };
  const std::string nonmono = with(drag, "0.60,0.350", "0.40,0.350");  // after 0.50
  expect_error(s, "nonmonotonic", use_drag("drag_nonmonotonic", nonmono),
               {(s.dir / "drag_nonmonotonic.csv").string(), "abscissa 0.400000", "0.500000",
                "expected strictly increasing"});
  const std::string with_nan = with(drag, "0.70,0.365", "0.70,nan");
  expect_error(s, "nan", use_drag("drag_nan", with_nan),
               {(s.dir / "drag_nan.csv").string() + ":" + std::to_string(line_of(with_nan, "0.70,nan")),
                "column 'cd'", "'nan' is not finite"});
  expect_error(s, "empty", use_drag("drag_empty", ""),
               {(s.dir / "drag_empty.csv").string(), "no header line"});
  expect_error(s, "missing_csv", with(t, "drag_table = \"drag_cd_vs_mach.csv\"", "drag_table = \"no_such.csv\""),
               {(s.dir / "missing_csv.toml").string(), "aerodynamics.drag_table = \"no_such.csv\"",
                (s.dir / "no_such.csv").string(), "does not exist"});
}

TEST_CASE("study errors: --set", "[study]") {
  const Scratch s;
  const std::string& t = s.study_text;
  expect_error(s, "set_malformed", t, {(s.dir / "set_malformed.toml").string(),
               "--set vehicle.payload_mass_kg: expected key.path=value"},
               "--set vehicle.payload_mass_kg");
  expect_error(s, "set_bad_value", t, {"vehicle.stage1.propellant_mass_kg = -1: must be > 0"},
               "--set vehicle.stage1.propellant_mass_kg=-1");
  // The negative-mass study, repaired on the command line: exit 0 and the file is written.
  const fs::path study = s.dir / "set_fixes.toml";
  write_text(study, with(t, "propellant_mass_kg = 850000.0", "propellant_mass_kg = -5"));
  const fs::path h5 = s.dir / "set_fixes.h5";
  const Run r = theo_fly(s, study, "--set vehicle.stage1.propellant_mass_kg=850000 -o '" + h5.string() + "'");
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 0);
  CHECK(fs::exists(h5));
}

TEST_CASE("study: theo fly succeeds, writes an HDF5 history and JSON", "[study]") {
  const Scratch s;
  const fs::path study = s.dir / "ok.toml";
  write_text(study, s.study_text);
  const fs::path h5 = s.dir / "ok.h5";
  const Run r = theo_fly(s, study, "--json -o '" + h5.string() + "'");
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  // JSON-ish: one object, balanced quotes, the burnout status.
  const std::string& j = r.out;
  REQUIRE(!j.empty());
  CHECK(j.front() == '{');
  CHECK(j.find_last_of('}') != std::string::npos);
  CHECK(std::count(j.begin(), j.end(), '"') % 2 == 0);
  CHECK(j.find("\"status_name\": \"burnout\"") != std::string::npos);
  CHECK(j.find("nan") == std::string::npos);
  REQUIRE(fs::exists(h5));
  const auto f = theo::hdf5::File::open(h5, theo::hdf5::FileMode::read_only);
  const auto g = theo::hdf5::Group::open(f, "flight");
  const auto time = theo::hdf5::Dataset::open(g, "time_s").read<double>();
  REQUIRE(time.size() > 100);  // ~500 s at a 1 s history interval
  CHECK(time.front() == 0.0);
  // Increasing, except that every event instant (pitch-event edges, thrust-curve breakpoints,
  // separations, jettison, burnout) is recorded just before and just after the event (by design,
  // engine/flight/flight.cpp), and may coincide with a regular 1 s sample: a time repeats at most 3 times.
  std::size_t repeats = 0, run = 1;
  bool non_decreasing = true, short_runs = true;
  for (std::size_t i = 1; i < time.size(); ++i) {
    non_decreasing = non_decreasing && time[i] >= time[i - 1];
    run = time[i] == time[i - 1] ? run + 1 : 1;
    repeats += time[i] == time[i - 1];
    short_runs = short_runs && run <= 3;
  }
  CHECK(non_decreasing);
  CHECK(short_runs);
  // At the 1 s interval, the distinct times are the ~507 regular samples plus the events.
  CHECK(time.size() - repeats >= static_cast<std::size_t>(time.back()));
  // The text summary (no --json) also succeeds.
  const Run text = theo_fly(s, study);
  CHECK(text.exit_code == 0);
  CHECK(text.out.find("status burnout") != std::string::npos);
}

TEST_CASE("study errors: a [study] remove entry that is not in the base", "[study]") {
  const Scratch s;
  write_text(s.dir / "remove_base.toml", s.study_text);
  const std::string derived = "[study]\nbase = \"remove_base.toml\"\nname = \"variant\"\n"
                              "remove = [\"vehicle.boosters\", \"vehicle.stage3\"]\n";
  expect_error(s, "remove_missing", derived,
               {(s.dir / "remove_missing.toml").string(), "study.remove[1] = \"vehicle.stage3\"",
                "not in the base study", (s.dir / "remove_base.toml").string()});
}
