#pragma once
/// `ColumnTable`: a group of N named extendible 1-D columns that grow together, one row per sweep
/// case. Each column is an ordinary dataset (chunked, filtered, with `units` and `description`), so
/// h5py/pandas/MATLAB users read `/cases/altitude_m` directly; there is no compound type.
///
/// Rows are appended in blocks from column-major buffers (one span per column). Columns are
/// written one after the other, so after a crash or a write error they may differ in length:
/// rows() is the shortest, i.e. the rows complete in every column, and resume truncates to it.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "io/hdf5/hdf5_dataset.hpp"
#include "io/hdf5/hdf5_file.hpp"

namespace theo::hdf5 {

/// One column: its dataset name, numeric element type and attributes.
struct ColumnSpec {
  std::string name;
  ElementType type = ElementType::float64;
  std::string units;
  std::string description;
};

/// A block of one column's values; a std::vector<T> converts implicitly.
using ColumnData = std::variant<std::span<const double>, std::span<const std::int64_t>,
                                std::span<const std::int32_t>, std::span<const std::int8_t>>;

class ColumnTable {
 public:
  /// Creates group `name` below `parent` with empty columns `columns`, in that order.
  static ColumnTable create(const Location& parent, const std::string& name,
                            std::span<const ColumnSpec> columns, const Chunking& chunking);
  /// Opens an existing table, which must hold exactly the columns `columns` (same names, element
  /// types and units; any order in the file); H5Error naming the first difference otherwise.
  static ColumnTable open(const Location& parent, const std::string& name,
                          std::span<const ColumnSpec> columns);

  const Group& group() const noexcept { return group_; }
  std::span<const ColumnSpec> columns() const noexcept { return specs_; }
  /// The column called `column_name`; std::out_of_range if there is none.
  const Dataset& column(std::string_view column_name) const;

  /// Rows complete in every column: the shortest column's length.
  hsize_t rows() const;
  /// Appends one block: `block[i]` holds the new values of columns()[i]; all the same length and
  /// of the column's type (std::invalid_argument otherwise, before anything is written).
  void append(std::span<const ColumnData> block);
  /// Sets every column's length to `rows` (resume: drop a partially written block).
  void truncate(hsize_t rows);
  /// Flushes every column (SWMR writer: makes the appended rows visible to readers).
  void flush() const;
  /// Refreshes every column (SWMR reader: see rows appended since).
  void refresh();

 private:
  ColumnTable(Group group, std::vector<ColumnSpec> specs, std::vector<Dataset> datasets)
      : group_(std::move(group)), specs_(std::move(specs)), datasets_(std::move(datasets)) {}

  Group group_;
  std::vector<ColumnSpec> specs_;
  std::vector<Dataset> datasets_;  ///< same order as specs_
};

}  // namespace theo::hdf5
