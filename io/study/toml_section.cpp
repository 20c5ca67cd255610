#include "io/study/toml_section.hpp"

#include "io/files/input_path.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"

namespace theo {

bool is_positive(double v) { return v > 0.0; }
bool is_non_negative(double v) { return v >= 0.0; }
bool is_fraction_open(double v) { return v > 0.0 && v < 1.0; }

TomlSection::TomlSection(const toml::table& table, std::filesystem::path file, std::string path)
    : table_(table), file_(std::move(file)), path_(std::move(path)) {}

std::string TomlSection::key_path(const std::string& key) const {
  if (key.empty()) return path_;  // the section itself (e.g. "sweep.axes: no axes")
  return path_.empty() ? key : path_ + "." + key;
}

std::string TomlSection::value_text(const std::string& key) const {
  const toml::node* n = table_.get(key);
  if (!n) return "";
  std::ostringstream os;
  if (n->is_string()) {
    os << '"' << n->value_or(std::string{}) << '"';
  } else if (n->is_table()) {
    os << "{...}";
  } else if (n->is_array()) {
    os << "[...]";
  } else if (n->is_floating_point()) {
    // Shortest text that reads back as the same double (0.1, not 0.10000000000000001).
    const double v = n->value<double>().value();
    std::string t = number_text(v);
    if (std::isfinite(v) && t.find_first_of(".e") == std::string::npos) t += ".0";
    os << t;
  } else {
    n->visit([&](const auto& v) { os << v; });
  }
  return os.str();
}

void TomlSection::fail(const std::string& key, const std::string& message) const {
  const std::string text = value_text(key);
  throw ConfigError(file_.string() + ": " + key_path(key) + (text.empty() ? "" : " = " + text) +
                    ": " + message);
}

const toml::node& TomlSection::require(const std::string& key) const {
  used_.insert(key);
  const toml::node* n = table_.get(key);
  if (!n) {
    throw ConfigError(file_.string() + ": " + key_path(key) + ": missing (required)");
  }
  return *n;
}

double TomlSection::number(const std::string& key) const {
  const toml::node& n = require(key);
  if (!n.is_number()) fail(key, "expected a number");
  const double v = n.value<double>().value();
  if (!std::isfinite(v)) fail(key, "must be finite");
  return v;
}

double TomlSection::number(const std::string& key, double fallback) const {
  used_.insert(key);
  return has(key) ? number(key) : fallback;
}

double TomlSection::number_where(const std::string& key, bool (*ok)(double), const char* what) const {
  const double v = number(key);
  if (!ok(v)) fail(key, std::string("must be ") + what);
  return v;
}

double TomlSection::number_where(const std::string& key, double fallback, bool (*ok)(double),
                                 const char* what) const {
  used_.insert(key);
  return has(key) ? number_where(key, ok, what) : fallback;
}

long TomlSection::integer_at_least(const std::string& key, long minimum) const {
  const toml::node& n = require(key);
  if (!n.is_integer()) fail(key, "expected an integer");
  const long v = static_cast<long>(n.value<int64_t>().value());
  if (v < minimum) fail(key, "must be >= " + std::to_string(minimum));
  return v;
}

long TomlSection::integer_at_least(const std::string& key, long fallback, long minimum) const {
  used_.insert(key);
  return has(key) ? integer_at_least(key, minimum) : fallback;
}

bool TomlSection::boolean(const std::string& key, bool fallback) const {
  used_.insert(key);
  if (!has(key)) return fallback;
  const toml::node& n = require(key);
  if (!n.is_boolean()) fail(key, "expected true or false");
  return n.value<bool>().value();
}

std::string TomlSection::string(const std::string& key) const {
  const toml::node& n = require(key);
  if (!n.is_string()) fail(key, "expected a string");
  return n.value<std::string>().value();
}

std::string TomlSection::string(const std::string& key, const std::string& fallback) const {
  used_.insert(key);
  return has(key) ? string(key) : fallback;
}

std::string TomlSection::choice(const std::string& key, const std::vector<std::string>& choices,
                                const std::optional<std::string>& fallback) const {
  used_.insert(key);
  if (!has(key) && fallback) return *fallback;
  const std::string v = string(key);
  for (const auto& c : choices) {
    if (v == c) return v;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "\"" : ", \"") + c + "\"";
  fail(key, "expected one of " + list);
}

std::filesystem::path TomlSection::existing_file(const std::string& key) const {
  const std::filesystem::path p = file_.parent_path() / string(key);
  if (const std::string why = unreadable_reason(p); !why.empty()) fail(key, "file " + p.string() + " " + why);
  return p;
}

TomlSection TomlSection::section(const std::string& key) const {
  const toml::node& n = require(key);
  if (!n.is_table()) fail(key, "expected a table");
  return TomlSection(*n.as_table(), file_, key_path(key));
}

std::optional<TomlSection> TomlSection::optional_section(const std::string& key) const {
  used_.insert(key);
  if (!has(key)) return std::nullopt;
  return section(key);
}

std::vector<TomlSection> TomlSection::section_array(const std::string& key) const {
  used_.insert(key);
  std::vector<TomlSection> out;
  if (!has(key)) return out;
  const toml::array* arr = table_.get(key)->as_array();
  if (!arr) fail(key, "expected an array of tables");
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::table* t = (*arr)[i].as_table();
    if (!t) fail(key, "element " + std::to_string(i) + " is not a table");
    out.emplace_back(*t, file_, key_path(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

void TomlSection::finish() const {
  for (const auto& [k, v] : table_) {
    const std::string key(k.str());
    if (!used_.count(key)) {
      throw ConfigError(file_.string() + ": " + key_path(key) + ": unknown key");
    }
  }
}

}  // namespace theo
