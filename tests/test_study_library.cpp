/// The shipped configuration library (studies/configurations/, Ritter 2012 Table 8.1): every study
/// loads and flies to burnout, its GLOW is the closed-form sum of its masses, and its [optimize]
/// table names design parameters that exist on that vehicle with the design inside the bounds.
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <set>

#include "engine/flight/flight.hpp"
#include "engine/design/design_parameters.hpp"
#include "io/study/study.hpp"

namespace fs = std::filesystem;

namespace {

/// Propellant per motor of the catalog's boosters [kg] as studies/catalog/SOURCES.md states them
/// (the thesis's tables divided by the booster count); the loader integrates the thrust curves.
const std::map<std::string, double> kCatalogPropellantKg = {
    {"RSRM", 501699.5}, {"RSRM V", 626728.5}, {"M550 FW3", 260815.0}, {"P80", 88187.9}};

/// Propellant + inert of a stage [kg]; with an inert fraction eps, m_p + eps m_p / (1 - eps) =
/// m_p / (1 - eps) (thesis Eq. 7.1).
double stage_mass_kg(const theo::CoreStage& s) {
  return s.inert_fraction ? s.propellant_mass_kg / (1.0 - *s.inert_fraction)
                          : s.propellant_mass_kg + s.inert_mass_kg;
}

std::vector<fs::path> library() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(THEO_SOURCE_DIR) / "studies" / "configurations")) {
    if (e.path().extension() == ".toml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("configuration library: every study loads, flies to burnout, GLOW is its mass sum", "[study][library]") {
  const std::vector<fs::path> files = library();
  REQUIRE(files.size() == 14);  // A, B, C x3, D x3 and D 100 t core free, E x2, F, G and G core free
  std::set<std::string> names;
  for (const fs::path& f : files) {
    INFO(f.string());
    const theo::Study st = theo::load_study(f);
    names.insert(st.name);
    const theo::Vehicle& v = st.flight.vehicle;
    double closed_form = v.payload_mass_kg + v.shroud_mass_kg;
    if (v.boosters) {
      const theo::BoosterSet& b = *v.boosters;
      REQUIRE(kCatalogPropellantKg.count(b.motor.name) == 1);
      closed_form += b.count * (b.motor.inert_mass_kg +
                                b.thrust_factor * b.burn_time_scale * kCatalogPropellantKg.at(b.motor.name));
    }
    for (const auto* s : {&v.stage1, &v.stage2}) {
      if (*s) closed_form += stage_mass_kg(**s);
    }
    const theo::FlightResult r = theo::fly(st.flight);
    CHECK(r.status == theo::FlightStatus::Burnout);
    // The curve integral matches SOURCES.md to its stated 0.1 kg (per motor, scaled by k*s).
    const double booster_scale = v.boosters ? v.boosters->count * v.boosters->thrust_factor * v.boosters->burn_time_scale : 0;
    CHECK(r.glow_kg == Approx(closed_form).margin(0.1 * booster_scale + 1e-6));
    CHECK(r.glow_kg == Approx(v.glow_kg()).margin(1e-6));
  }
  CHECK(names.size() == files.size());  // distinct names, so outputs never collide
}

TEST_CASE("configuration library: GLOW of each thesis design matches Table 8.1 / Chapter 7", "[study][library]") {
  // The thesis rounds each inert mass to the kilogram; configuration B's Table 7.13 masses sum to
  // 3,400,268 kg, 1,191 kg below its printed GLOW (docs/configurations.md), hence 0.05 %.
  const std::map<std::string, double> thesis_glow_kg = {
      {"config_a_upgraded", 3283966},   {"config_b_rsrm_v_130t", 3401459},
      {"config_c_m550_130t", 2994521},  {"config_c_m550_100t", 2354541},
      {"config_c_m550_60t", 1524120},   {"config_d_p80_130t", 2806800},
      {"config_d_p80_100t", 2301634},   {"config_d_p80_60t", 1438411},
      {"config_e_two_stage_130t", 2899915}, {"config_e_two_stage_100t", 2459514},
      {"config_g_rsrm_v_1p5_stage", 3189645},
      // The core-free variants fly their parent's thesis design.
      {"config_d_p80_100t_core_free", 2301634}, {"config_g_rsrm_v_1p5_stage_core_free", 3189645}};
  for (const fs::path& f : library()) {
    const theo::Study st = theo::load_study(f);
    const auto it = thesis_glow_kg.find(st.name);
    if (it == thesis_glow_kg.end()) {
      CHECK(st.name == "config_f_booster_stage");  // §7.7: no design reached orbit
      continue;
    }
    INFO(st.name);
    CHECK(st.flight.vehicle.glow_kg() == Approx(it->second).epsilon(5e-4));
  }
}

TEST_CASE("configuration library: [optimize] variables exist on each vehicle and bracket the design", "[study][library]") {
  for (const fs::path& f : library()) {
    const theo::Study st = theo::load_study(f);
    INFO(st.name);
    const toml::table* opt = st.resolved["optimize"].as_table();
    REQUIRE(opt != nullptr);
    CHECK((*opt)["objective"].value<std::string>() == std::optional<std::string>("minimize glow_kg"));
    const toml::table* vars = (*opt)["variables"].as_table();
    REQUIRE(vars != nullptr);
    REQUIRE(!vars->empty());
    for (const auto& [key, node] : *vars) {
      const std::string k(key.str());
      INFO(k);
      const theo::DesignParameter p = theo::find_design_parameter(k, st.flight, st.file.string());
      const double design = p.value_in(st.flight);
      const toml::table& bounds = *node.as_table();
      if (const toml::array* values = bounds["values"].as_array()) {
        CHECK(p.integer());
        bool listed = false;
        for (const auto& v : *values) listed = listed || v.value<double>() == design;
        CHECK(listed);
      } else {
        const double lo = bounds["min"].value<double>().value(), hi = bounds["max"].value<double>().value();
        CHECK(lo < hi);
        CHECK(p.admits(lo));
        CHECK(p.admits(hi));
        CHECK(design >= lo);
        CHECK(design <= hi);
      }
    }
    if (const toml::table* seed = (*opt)["seed_sweep"].as_table()) {
      for (const auto& [key, node] : *seed) {
        INFO(std::string(key.str()));
        REQUIRE(vars->contains(key.str()));  // a seed axis is one of the variables, inside its bounds
        const toml::table& var = *(*vars)[key.str()].as_table();
        const toml::table& axis = *node.as_table();
        CHECK(axis["min"].value<double>().value() >= var["min"].value<double>().value());
        CHECK(axis["max"].value<double>().value() <= var["max"].value<double>().value());
      }
    }
  }
}
