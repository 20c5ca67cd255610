#include "io/study/suggestion.hpp"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace theo {

namespace {

/// Short names a study author may write for what THEO spells out, as whole words of a key.
constexpr std::pair<std::string_view, std::string_view> kSynonyms[] = {
    {"alpha", "angle_of_attack"}, {"aoa", "angle_of_attack"}, {"q", "dynamic_pressure"},
    {"fpa", "flight_path_angle"}, {"prop", "propellant"},      {"az", "azimuth"},
};

/// `name` in lower case with the synonyms spelled out, word by word (words split at '_' and '.').
std::string normalized(const std::string& name) {
  std::string out, word;
  const auto flush = [&] {
    for (const auto& [short_name, long_name] : kSynonyms) {
      if (word == short_name) {
        word = long_name;
        break;
      }
    }
    out += word;
    word.clear();
  };
  for (char c : name) {
    if (c == '_' || c == '.') {
      flush();
      out += c;
    } else {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  flush();
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::optional<std::string> nearest_name(const std::string& name, const std::vector<std::string>& candidates) {
  const std::string n = normalized(name);
  const std::size_t allowed = std::max<std::size_t>(2, n.size() / 3);
  std::optional<std::string> best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(n, normalized(c));
    if (d < best_distance && c != name) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  const auto best = nearest_name(name, candidates);
  return best ? " (did you mean \"" + *best + "\"?)" : "";
}

}  // namespace theo
