#include "io/study/csv_table.hpp"

#include "io/files/input_path.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>

#include "engine/core/config_error.hpp"

namespace theo {
namespace {

std::string_view trim(std::string_view s) {
  constexpr std::string_view kBlank = " \t\r\n\v\f";
  const auto first = s.find_first_not_of(kBlank);
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(kBlank) - first + 1);
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

std::string where(const std::filesystem::path& file, std::size_t line) {
  return file.string() + ":" + std::to_string(line);
}

double parse_number(std::string_view text, const std::filesystem::path& file, std::size_t line,
                    const std::string& column) {
  const std::string context = where(file, line) + ": column '" + column + "': ";
  if (text.empty()) throw ConfigError(context + "empty field: expected a number");
  std::string_view digits = text;
  if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) {
    throw ConfigError(context + "'" + std::string(text) + "' is out of the range of a double");
  }
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    throw ConfigError(context + "'" + std::string(text) +
                      "' is not a number: expected a decimal number such as 1.5 or -2e-3");
  }
  if (!std::isfinite(value)) {
    throw ConfigError(context + "'" + std::string(text) + "' is not finite: expected a finite number");
  }
  return value;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

const std::vector<double>& CsvTable::column(std::string_view name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw ConfigError(file.string() + ": no column '" + std::string(name) + "' (columns: " +
                      joined(names) + ")");
  }
  return columns[static_cast<std::size_t>(it - names.begin())];
}

CsvTable read_csv(const std::filesystem::path& file, const std::vector<std::string>& required_columns) {
  if (const std::string why = unreadable_reason(file); !why.empty()) {
    throw ConfigError(file.string() + ": cannot read table: " + why);
  }
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot read table: cannot open the file");

  CsvTable table{file, {}, {}};
  std::size_t header_line = 0;
  std::size_t line_number = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    std::string_view text = line;
    if (line_number == 1 && text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 BOM
    text = trim(text);
    if (text.empty() || text.front() == '#') continue;
    const auto fields = split_fields(text);
    if (header_line == 0) {
      header_line = line_number;
      for (const auto field : fields) {
        const std::string name(field);
        if (name.empty()) {
          throw ConfigError(where(file, line_number) + ": header has an empty column name (column " +
                            std::to_string(table.names.size() + 1) + ")");
        }
        if (std::find(table.names.begin(), table.names.end(), name) != table.names.end()) {
          throw ConfigError(where(file, line_number) + ": header names column '" + name + "' twice");
        }
        table.names.push_back(name);
      }
      for (const auto& required : required_columns) {
        if (std::find(table.names.begin(), table.names.end(), required) == table.names.end()) {
          throw ConfigError(where(file, line_number) + ": missing required column '" + required +
                            "' (header has: " + joined(table.names) + ")");
        }
      }
      table.columns.resize(table.names.size());
      continue;
    }
    if (fields.size() != table.names.size()) {
      throw ConfigError(where(file, line_number) + ": " + std::to_string(fields.size()) +
                        " fields but the header (line " + std::to_string(header_line) + ") has " +
                        std::to_string(table.names.size()) + " columns");
    }
    for (std::size_t j = 0; j < fields.size(); ++j) {
      table.columns[j].push_back(parse_number(fields[j], file, line_number, table.names[j]));
    }
  }
  if (in.bad()) throw ConfigError(file.string() + ": read error after line " + std::to_string(line_number));
  if (header_line == 0) {
    throw ConfigError(file.string() + ": no header line: expected a line of comma-separated column names");
  }
  if (table.rows() == 0) {
    throw ConfigError(where(file, header_line) + ": no data rows after the header: expected at least one");
  }
  return table;
}

Table1D table_from_csv(const std::filesystem::path& file, const std::string& x_column,
                       const std::string& y_column) {
  const CsvTable table = read_csv(file, {x_column, y_column});
  return Table1D(table.column(x_column), table.column(y_column),
                 file.string() + " (" + y_column + " vs " + x_column + ")");
}

}  // namespace theo
