/// Study inheritance with `[study] remove = [...]` (a variant deletes tables, sweep axes, the
/// boosters or a pitch event of its merged base before its own tables apply), and secondary pitch
/// events that run `until_burnout` (their end follows the vehicle's final burnout).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/config_error.hpp"
#include "engine/flight/flight.hpp"
#include "engine/design/design_parameters.hpp"
#include "io/study/study.hpp"

namespace fs = std::filesystem;

namespace {

/// A scratch directory holding a copy of the validation study as `base.toml` (paths absolute) with
/// a `[sweep]` whose axis key has dots, so derived studies can be written next to it.
struct Scratch {
  fs::path dir;
  Scratch() {
    dir = fs::temp_directory_path() / ("theo_study_inheritance_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path src = fs::path(THEO_SOURCE_DIR) / "studies" / "validation";
    std::ifstream in(src / "validation.toml");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    for (const std::string name : {"../catalog/engines.toml", "../catalog/boosters.toml", "drag_cd_vs_mach.csv",
                                   "lift_cl_alpha_vs_mach.csv"}) {
      const auto at = text.find("\"" + name + "\"");
      REQUIRE(at != std::string::npos);
      text.replace(at + 1, name.size(), (src / name).lexically_normal().string());
    }
    text += "\n[sweep.axes]\n\"pitch.primary.rate_deg_s\" = { values = [-0.4, -0.42] }\npitch_start_s = 8.7\n";
    write("base.toml", text);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream out(dir / name);
    out << text;
    REQUIRE(out.good());
    return dir / name;
  }
  /// A study deriving from base.toml with `body` after its [study] table.
  fs::path derived(const std::string& name, const std::string& study_keys, const std::string& body = "") const {
    return write(name + ".toml", "[study]\nbase = \"base.toml\"\nname = \"" + name + "\"\n" + study_keys + "\n" + body);
  }
};

std::string error_of(const fs::path& file) {
  try {
    theo::load_study(file);
  } catch (const theo::ConfigError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("study remove: a variant deletes the boosters, a sweep axis and a pitch event of its base", "[study]") {
  const Scratch s;
  const theo::Study base = theo::load_study(s.dir / "base.toml");
  REQUIRE(base.flight.vehicle.boosters);
  REQUIRE(base.flight.pitch.secondary.size() == 4);

  const theo::Study two_stage = theo::load_study(s.derived(
      "two_stage", "remove = [\"vehicle.boosters\", 'sweep.axes.\"pitch.primary.rate_deg_s\"', \"pitch.secondary[3]\"]"));
  CHECK_FALSE(two_stage.flight.vehicle.boosters);
  // Nothing else changed: the GLOW drops by exactly the boosters' loaded mass.
  CHECK(two_stage.flight.vehicle.glow_kg() ==
        Approx(base.flight.vehicle.glow_kg() - base.flight.vehicle.boosters->loaded_mass_kg()).epsilon(1e-15));
  const toml::table& axes = *two_stage.resolved["sweep"]["axes"].as_table();
  CHECK_FALSE(axes.contains("pitch.primary.rate_deg_s"));
  CHECK(axes.contains("pitch_start_s"));
  REQUIRE(two_stage.flight.pitch.secondary.size() == 3);
  CHECK(two_stage.flight.pitch.secondary[2].rate_rad_s == base.flight.pitch.secondary[2].rate_rad_s);
  CHECK_FALSE(two_stage.resolved["study"].as_table()->contains("remove"));  // consumed by the merge

  // Removed, then restated: nothing of the base's table survives (thrust_factor was only there).
  const theo::Study restated = theo::load_study(s.derived(
      "restated", "remove = [\"vehicle.boosters\"]", "[vehicle.boosters]\nmotor = \"P80\"\ncount = 6\n"));
  REQUIRE(restated.flight.vehicle.boosters);
  CHECK(restated.flight.vehicle.boosters->count == 6);
  CHECK(restated.flight.vehicle.boosters->motor.name == "P80");
  // A whole table: the derived study has no [sweep].
  const theo::Study no_sweep = theo::load_study(s.derived("no_sweep", "remove = [\"sweep\"]"));
  CHECK_FALSE(no_sweep.resolved.contains("sweep"));
}

TEST_CASE("study remove: bad entries name the file, the key and the value", "[study]") {
  const Scratch s;
  const fs::path missing = s.derived("missing", "remove = [\"sweep\", \"vehicle.boostres\"]");
  const std::string e = error_of(missing);
  CHECK(contains(e, missing.string() + ": study.remove[1] = \"vehicle.boostres\": not in the base study"));
  CHECK(contains(e, (s.dir / "base.toml").string()));
  CHECK(contains(error_of(s.derived("no_element", "remove = [\"pitch.secondary[4]\"]")),
                 "study.remove[0] = \"pitch.secondary[4]\": not in the base study"));
  CHECK(contains(error_of(s.derived("bad_index", "remove = [\"pitch.secondary[x]\"]")),
                 "study.remove[0] = \"pitch.secondary[x]\": malformed index in '[x]'"));
  CHECK(contains(error_of(s.derived("not_array", "remove = \"sweep\"")),
                 "study.remove = \"sweep\": expected an array of key paths"));
  CHECK(contains(error_of(s.derived("not_string", "remove = [3]")), "study.remove[0]: expected a key path string"));
  const fs::path orphan = s.write("orphan.toml", "[study]\nname = \"orphan\"\nremove = [\"sweep\"]\n");
  CHECK(contains(error_of(orphan), orphan.string() + ": study.remove = [...]: needs study.base"));
  try {
    theo::load_study(s.dir / "base.toml", {"study.remove=[\"sweep\"]"});
    FAIL("--set study.remove was accepted");
  } catch (const theo::ConfigError& e) {
    CHECK(contains(e.what(), "study.remove = [...]: edits the base while a study file is merged"));
  }
}

TEST_CASE("pitch until_burnout: the event ends at final burnout, wherever propellant puts it", "[study][flight]") {
  const Scratch s;
  const std::string to_burnout = "[pitch]\nsecondary = [\n"
                                 "  { start_s = 108.0, duration_s = 25.0,  rate_deg_s = 0.0117503 },\n"
                                 "  { start_s = 133.0, duration_s = 50.0,  rate_deg_s = -0.0116578 },\n"
                                 "  { start_s = 183.0, duration_s = 75.0,  rate_deg_s = -0.0915362 },\n"
                                 "  { start_s = 258.0, until_burnout = true, rate_deg_s = -0.164918 },\n]\n";
  theo::FlightConfig c = theo::load_study(s.derived("to_burnout", "", to_burnout)).flight;
  REQUIRE(c.pitch.secondary[3].until_burnout);
  for (const double stage2_kg : {500000.0, 450000.0}) {  // burnout moves by ~23 s
    c.vehicle.stage2->set_propellant_mass(stage2_kg);
    const double burnout_s = c.vehicle.final_burnout_s();
    const std::vector<theo::PitchEvent> ev = c.pitch.events(burnout_s);
    REQUIRE(ev.size() == 5);
    CHECK(ev[4].duration_s == burnout_s - 258.0);
    CHECK(ev[3].duration_s == 75.0);
    // The same flight with the end written out as a duration: identical to the last bit.
    theo::FlightConfig fixed = c;
    fixed.pitch.secondary[3].until_burnout = false;
    fixed.pitch.secondary[3].duration_s = burnout_s - 258.0;
    const theo::FlightResult a = theo::fly(c), b = theo::fly(fixed);
    CHECK(a.status == theo::FlightStatus::Burnout);
    CHECK(a.time_s == Approx(burnout_s).epsilon(1e-12));
    CHECK(a.altitude_m == b.altitude_m);
    CHECK(a.inertial_speed_m_s == b.inertial_speed_m_s);
    CHECK(a.inertial_fpa_rad == b.inertial_fpa_rad);
  }
  // An event that starts after burnout never runs: duration clamps to zero.
  c.pitch.secondary[3].start_s = 1e4;
  CHECK(c.pitch.events(c.vehicle.final_burnout_s())[4].duration_s == 0.0);
  // The registry refuses a duration for it (it has none).
  CHECK_THROWS_WITH(theo::find_design_parameter("pitch.secondary[3].duration_s", c, "axis"),
                    Catch::Contains("axis: pitch.secondary[3] runs until burnout"));
  CHECK_NOTHROW(theo::find_design_parameter("pitch.secondary[3].rate_deg_s", c, "axis"));
}

TEST_CASE("pitch until_burnout: misuse is reported precisely", "[study]") {
  const Scratch s;
  const std::string head = "[pitch]\nsecondary = [\n"
                           "  { start_s = 108.0, duration_s = 25.0,  rate_deg_s = 0.0117503 },\n";
  const fs::path both = s.derived("both", "", head + "  { start_s = 133.0, duration_s = 50.0, until_burnout = true, rate_deg_s = -0.01 },\n]\n");
  CHECK(contains(error_of(both), both.string() + ": pitch.secondary[1].duration_s = 50.0: give duration_s or until_burnout = true, not both"));
  const fs::path after = s.derived("after", "", head + "  { start_s = 133.0, until_burnout = true, rate_deg_s = -0.01 },\n"
                                                       "  { start_s = 300.0, duration_s = 5.0, rate_deg_s = -0.01 },\n]\n");
  CHECK(contains(error_of(after), "pitch.secondary[2].start_s = 300.0: must be >= the end of pitch.secondary[1] (runs until burnout)"));
  const fs::path not_bool = s.derived("not_bool", "", head + "  { start_s = 133.0, until_burnout = 1, rate_deg_s = -0.01 },\n]\n");
  CHECK(contains(error_of(not_bool), "pitch.secondary[1].until_burnout = 1: expected true or false"));
  const fs::path primary = s.derived("primary", "", "[pitch.primary]\nuntil_burnout = true\n");
  CHECK(contains(error_of(primary), "pitch.primary.until_burnout: unknown key"));
}
