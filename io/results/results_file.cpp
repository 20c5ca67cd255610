#include "io/results/results_file.hpp"

#include <sstream>

#include "engine/core/config_error.hpp"
#include "engine/design/design_parameters.hpp"

namespace theo {

ResultsKind results_kind(const hdf5::File& file) {
  const auto is = [&](const char* name, const char* value) {
    return file.has_attribute(name) && file.attribute<std::string>(name) == value;
  };
  if (!is("creator", "THEO")) return ResultsKind::foreign;
  if (is("file_kind", "sweep")) return ResultsKind::sweep;
  if (is("file_kind", "optimization")) return ResultsKind::optimization;
  if (!file.has_attribute("file_kind") && file.contains("flight")) return ResultsKind::flight;
  return ResultsKind::unknown;
}

hdf5::File open_results_file(const std::string& path, const std::string& expected) {
  try {
    return hdf5::File::open(path, hdf5::FileMode::read_only);
  } catch (const hdf5::H5Error& e) {
    throw ConfigError(path + ": not a THEO " + expected + ": cannot open it as HDF5 (" +
                      (e.detail().empty() ? std::string(e.what()) : e.detail()) + ")");
  }
}

namespace {

/// The recorded resolved study lists [sweep.axes] in key order, but read_sweep_spec enumerates the
/// axes in the order their keys appear (the study's order). Re-key the axes in the file's grid
/// order (/grid axis_order) so the rebuilt study enumerates the same cases as the file's rows.
void order_sweep_axes(toml::table& root, const hdf5::File& file) {
  toml::table* sweep = root["sweep"].as_table();
  toml::table* axes = sweep ? (*sweep)["axes"].as_table() : nullptr;
  if (!axes || !file.contains("grid")) return;
  const hdf5::Group grid = hdf5::Group::open(file, "grid");
  if (!grid.has_attribute("axis_order")) return;
  std::istringstream is(grid.attribute<std::string>("axis_order"));
  std::string text;
  std::size_t found = 0;
  for (std::string name; std::getline(is, name);) {
    for (auto&& [key, node] : *axes) {
      const std::string k(key.str());
      if (canonical_design_key(k) != name) continue;
      if (k.find_first_of("\"\\\n") != std::string::npos) return;  // not a sweepable key anyway
      text += "\"" + k + "\" = 0\n";
      ++found;
    }
  }
  if (found != axes->size()) return;  // read_sweep_spec will report what does not fit
  toml::table ordered = toml::parse(text);  // keys with source positions in grid order
  for (auto&& [key, node] : ordered) ordered.insert_or_assign(key, std::move(*axes->get(key.str())));
  sweep->insert_or_assign("axes", std::move(ordered));
}

}  // namespace

Study recorded_study(const hdf5::File& file) {
  // The resolved study (bases merged, overrides applied, absolute paths) is what was flown.
  const std::string study_file = file.attribute<std::string>("study_file");
  toml::table table;
  try {
    table = toml::parse(file.attribute<std::string>("resolved_study"), study_file);
  } catch (const toml::parse_error& e) {
    throw ConfigError(file.file_path() + ": recorded resolved_study does not parse: " + std::string(e.description()));
  }
  order_sweep_axes(table, file);
  Study st = build_study(std::move(table), study_file);
  st.text = file.attribute<std::string>("study_text");
  std::istringstream is(file.attribute<std::string>("overrides"));
  for (std::string line; std::getline(is, line);) {
    if (!line.empty()) st.overrides.push_back(line);
  }
  return st;
}

}  // namespace theo
