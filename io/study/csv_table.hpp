#pragma once
/// The project's one numeric CSV reader: drag vs Mach, thrust curves, atmospheres, lift tables.
///
/// Format: lines whose first non-blank character is `#` are comments (put the data's source
/// there); blank lines are ignored; the first other line is the header of comma-separated column
/// names; every following line is a data row of comma-separated finite decimal numbers, one per
/// column. Whitespace around names and fields is trimmed; CRLF line ends and a UTF-8 byte-order
/// mark are accepted; quoting is not. Columns beyond the required ones are allowed (and read), so
/// a file may carry extra information; a misspelt required column is still reported as missing.
/// Every error is a ConfigError naming the file, the line, the column and the offending text.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/table1d.hpp"

namespace theo {

struct CsvTable {
  std::filesystem::path file;                ///< where it was read from (for messages)
  std::vector<std::string> names;            ///< column names in file order
  std::vector<std::vector<double>> columns;  ///< columns[j][i]: row i of column names[j]

  /// The column called `name`; throws ConfigError naming the file if there is none.
  const std::vector<double>& column(std::string_view name) const;
  /// Number of data rows (>= 1 for a table returned by read_csv).
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

/// Reads `file`; throws ConfigError if it cannot be read, lacks any of `required_columns`, has a
/// duplicate or empty column name, a row with the wrong number of fields, a field that is not a
/// finite number, or no data rows.
CsvTable read_csv(const std::filesystem::path& file, const std::vector<std::string>& required_columns);

/// Table1D of column `y_column` against `x_column` of `file` (x strictly increasing; Table1D's
/// "row N" in messages counts data rows).
Table1D table_from_csv(const std::filesystem::path& file, const std::string& x_column,
                       const std::string& y_column);

}  // namespace theo
