#include "io/results/history_csv.hpp"

#include <fstream>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"

namespace theo {

void write_history_csv(const std::filesystem::path& path, const FlightHistory& history) {
  std::ofstream out(path);
  if (!out) throw ConfigError(path.string() + ": cannot open for writing");
  out << "# THEO flight time history. Units:";
  for (const HistoryColumn& c : history_columns()) out << ' ' << c.name << '[' << c.units << ']';
  out << "\n";
  bool first = true;
  for (const HistoryColumn& c : history_columns()) {
    out << (first ? "" : ",") << c.name;
    first = false;
  }
  out << "\n";
  for (const FlightSample& s : history.samples) {
    first = true;
    for (const HistoryColumn& c : history_columns()) {
      out << (first ? "" : ",") << number_text(s.*c.member);
      first = false;
    }
    out << "\n";
  }
  if (!out) throw ConfigError(path.string() + ": write failed (disk full?)");
}

}  // namespace theo
