#pragma once
/// The sweep results file (the modern pitch.out): one HDF5 file per sweep, readable by h5py,
/// pandas, h5dump, HDFView and MATLAB, and live while the sweep runs (SWMR).
///
/// Layout:
///   /                 attributes: creator = "THEO", file_kind = "sweep", format_version,
///                     engine_version, study_name, study_file, study_text, resolved_study, overrides,
///                     fingerprint, grid, case_count, threads, options_given, options_used,
///                     start_utc (and end_utc, completed, wall_time_s once finished)
///   /grid/<axis>      the values of each axis (axis order in attribute "axis_order")
///   /cases/<column>   one row per case in grid-index order: case_index, each axis value, then
///                     every per-flight record (engine/flight/flight_result_columns.hpp); chunked,
///                     shuffle + deflate, each with `units` and `description`
///   /filter, /top     written after the sweep (io/sweep_filter_output.hpp)
///
/// Crash safety: rows are appended in index order; `case_index` is written last in every block,
/// so the committed row count is the length of its verified prefix. A resumed sweep truncates every
/// column to that count and continues; the data end up identical to an uninterrupted run's.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <oneapi/tbb/task_group.h>

#include "engine/sweep/sweep_grid.hpp"
#include "engine/sweep/sweep_runner.hpp"
#include "io/hdf5.hpp"
#include "io/study.hpp"

namespace theo {

inline constexpr std::int64_t kSweepFormatVersion = 1;

/// The chunking and filters of /cases (rows per chunk, deflate level, shuffle), for every table
/// of per-flight rows.
io::Chunking sweep_chunking();

/// The burnout-record columns (engine/flight/flight_result_columns.hpp) as HDF5 column specs.
std::vector<io::ColumnSpec> result_column_specs();

/// The columns of /cases for `grid`, in file order (case_index first).
std::vector<io::ColumnSpec> sweep_columns(const SweepGrid& grid);

/// Identifies the study text, overrides and grid: a resume must match it.
std::string sweep_fingerprint(const Study& study, const SweepGrid& grid);

class SweepWriter {
 public:
  SweepWriter(SweepWriter&&) = default;
  /// Waits for a chunk still being compressed (its rows are simply not committed).
  ~SweepWriter();
  /// Creates `path` (replacing it) with provenance and empty columns, then starts SWMR writing.
  static SweepWriter create(const std::filesystem::path& path, const Study& study, const SweepGrid& grid,
                            const std::string& options_given, const std::string& options_used, int threads);
  /// Opens an interrupted sweep of the same study and grid; throws ConfigError if the file is not
  /// a THEO sweep file, is of another format version, study or grid, or is already complete.
  static SweepWriter resume(const std::filesystem::path& path, const Study& study, const SweepGrid& grid);

  /// Rows committed so far (the next case index to fly).
  std::uint64_t committed_rows() const { return rows_; }
  /// Buffers one block of results; writes and flushes when a chunk is complete or a second has
  /// passed since the last flush.
  void append(const SweepBlock& block);
  /// Writes and flushes everything buffered (the submitted chunk, then the partial one).
  void flush();
  /// Flushes, closes, and records end time and completion in the root attributes.
  void finish(bool completed, double wall_time_s);
  /// Seconds spent inside HDF5 writes and flushes so far.
  double write_seconds() const { return write_seconds_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  SweepWriter(std::filesystem::path path, io::File file, io::ColumnTable table, const SweepGrid& grid,
              std::uint64_t rows);
  std::uint64_t chunk_rows() const;
  std::filesystem::path path_;
  std::unique_ptr<io::File> file_;
  std::unique_ptr<io::ColumnTable> table_;
  const SweepGrid* grid_;
  /// One chunk of every column: the raw rows, and (once a worker has compressed them) the
  /// shuffle+deflate encoding that H5Dwrite_chunk stores.
  struct Chunk {
    std::uint64_t offset = 0, rows = 0;
    std::vector<std::vector<std::uint8_t>> raw, encoded;
  };
  /// A complete chunk: compressed on a worker thread while the sweep goes on; written (in order)
  /// when the next one completes or at the next flush.
  void submit_complete_chunk();
  /// Waits for the submitted chunk's compression and writes it.
  void write_pending();
  /// Writes `c` (extent, then each column's chunk, case_index last) and flushes the datasets.
  void write_chunk(const Chunk& c);
  void sync_if_due();
  std::unique_ptr<Chunk> pending_;
  std::unique_ptr<oneapi::tbb::task_group> compressing_;
  std::uint64_t rows_ = 0;         ///< committed (written and flushed)
  std::uint64_t chunk_start_ = 0;  ///< first row of the chunk being filled (a chunk boundary)
  std::uint64_t unflushed_ = 0;    ///< rows buffered since the last flush
  /// Rows [chunk_start_, chunk_start_ + size) of each column, as raw little-endian bytes.
  std::vector<std::vector<std::uint8_t>> chunk_bytes_;
  std::vector<std::size_t> element_size_;
  std::chrono::steady_clock::time_point last_flush_, last_sync_;
  double write_seconds_ = 0;
};

/// Axis values, results and indices of every row of a finished or running sweep file.
struct SweepRows {
  std::vector<std::string> names;                 ///< /cases columns in file order
  std::vector<std::vector<double>> columns;       ///< every column as double
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  const std::vector<double>& column(const std::string& name) const;
};
/// The /cases column names in file order (axes, burnout record, case_index).
std::vector<std::string> sweep_column_names(const io::File& file);
/// Rows complete in every /cases column.
std::uint64_t sweep_row_count(const io::File& file);
/// Rows [offset, offset + count) of the columns `names` (as doubles): read big files in blocks.
SweepRows read_sweep_rows(const io::File& file, const std::vector<std::string>& names, std::uint64_t offset,
                          std::uint64_t count);
/// All of /cases (as doubles): for small files and tests; memory grows with the file.
SweepRows read_sweep_rows(const io::File& file);

/// Throws ConfigError "<context>: not a THEO sweep file" unless `file` is one (creator THEO, file_kind sweep).
void require_sweep_file(const io::File& file, const std::string& context);

/// Rebuilds the study recorded in a sweep file from its resolved_study attribute.
Study study_from_sweep_file(const io::File& file);

}  // namespace theo
