#include "io/sweep_file.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <ctime>
#include <functional>
#include <iomanip>
#include <sstream>

#include "engine/core/config_error.hpp"
#include "engine/flight/flight_result_columns.hpp"
#include "io/chunk_compressor.hpp"
#include "io/flight_output.hpp"
#include "engine/sweep/design_parameters.hpp"
#include "io/sweep_spec.hpp"
#include "theo/version.hpp"

namespace theo {

namespace {

constexpr const char* kCaseIndex = "case_index";
/// Rows per HDF5 chunk: the writer writes whole chunks (rewriting the last, partial one on a timed
/// flush), after this many seconds at the latest.
constexpr std::uint64_t kFlushRows = 4096;
/// zlib level of the deflate filter: 1 is ~3x faster than 6 for a few % larger files.
constexpr int kDeflateLevel = 1;
constexpr double kFlushSeconds = 1.0;
/// Durability against power loss: fsync at most this often.
constexpr double kSyncSeconds = 5.0;

io::ElementType element_type(ColumnKind k) {
  switch (k) {
    case ColumnKind::Real: return io::ElementType::float64;
    case ColumnKind::Integer: return io::ElementType::int64;
    case ColumnKind::Flag: return io::ElementType::int8;
  }
  return io::ElementType::float64;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::ostringstream ts;
  ts << std::put_time(&utc, "%Y-%m-%dT%H:%M:%SZ");
  return ts.str();
}

std::string grid_text(const SweepGrid& grid) {
  std::ostringstream os;
  os << std::setprecision(17);
  for (const SweepAxis& a : grid.axes()) {
    os << a.name << " [" << a.units << "]:";
    for (double v : a.values) os << ' ' << v;
    os << '\n';
  }
  return os.str();
}

/// Reopens `path` after close to add attributes (SWMR forbids new attributes while writing).
void set_root_attributes(const std::filesystem::path& path,
                         const std::function<void(const io::File&)>& write) {
  io::File f = io::File::open(path, io::FileMode::update_beside_readers);
  write(f);
  f.close();
}

}  // namespace

io::Chunking sweep_chunking() { return io::Chunking{kFlushRows, kDeflateLevel, true}; }

std::vector<io::ColumnSpec> result_column_specs() {
  std::vector<io::ColumnSpec> cols;
  for (const ResultColumn& c : result_columns()) {
    cols.push_back({c.name, element_type(c.kind), c.units, c.description});
  }
  return cols;
}

std::vector<io::ColumnSpec> sweep_columns(const SweepGrid& grid) {
  std::vector<io::ColumnSpec> cols;
  for (const SweepAxis& a : grid.axes()) {
    cols.push_back({a.name, io::ElementType::float64, a.units, "swept input " + a.name});
  }
  for (const io::ColumnSpec& c : result_column_specs()) cols.push_back(c);
  // Written last in every block: the commit marker (see the header).
  cols.push_back({kCaseIndex, io::ElementType::int64, "1", "grid index of the case (row number)"});
  return cols;
}

std::string sweep_fingerprint(const Study& study, const SweepGrid& grid) {
  const std::string all = resolved_text(study) + "\n--grid\n" + grid_text(grid);
  // FNV-1a 64: identifies, it does not protect.
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : all) h = (h ^ c) * 1099511628211ull;
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << h;
  return os.str();
}

SweepWriter::SweepWriter(std::filesystem::path path, io::File file, io::ColumnTable table,
                         const SweepGrid& grid, std::uint64_t rows)
    : path_(std::move(path)), file_(std::make_unique<io::File>(std::move(file))),
      table_(std::make_unique<io::ColumnTable>(std::move(table))), grid_(&grid), rows_(rows) {
  // Resume inside a chunk: reload its committed rows so the chunk is rewritten whole.
  chunk_start_ = rows_ - rows_ % kFlushRows;
  for (const io::ColumnSpec& c : table_->columns()) {
    element_size_.push_back(c.type == io::ElementType::int8 ? 1 : 8);
    std::vector<std::uint8_t> bytes;
    const io::Dataset& d = table_->column(c.name);
    const auto load = [&](auto tag) {
      using T = decltype(tag);
      const std::vector<T> v = d.read<T>(chunk_start_, rows_ - chunk_start_);
      const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
      bytes.assign(p, p + v.size() * sizeof(T));
    };
    if (rows_ > chunk_start_) {
      if (c.type == io::ElementType::float64) load(double{});
      else if (c.type == io::ElementType::int64) load(std::int64_t{});
      else load(std::int8_t{});
    }
    chunk_bytes_.push_back(std::move(bytes));
  }
  last_flush_ = last_sync_ = std::chrono::steady_clock::now();
}

SweepWriter SweepWriter::create(const std::filesystem::path& path, const Study& study, const SweepGrid& grid,
                                const std::string& options_given, const std::string& options_used,
                                int threads) {
  io::File f = io::File::create(path);
  write_provenance(f, study);
  f.set_attribute("file_kind", std::string_view("sweep"));
  f.set_attribute("format_version", kSweepFormatVersion);
  f.set_attribute("fingerprint", std::string_view(sweep_fingerprint(study, grid)));
  f.set_attribute("grid", std::string_view(grid_text(grid)));
  f.set_attribute("case_count", static_cast<std::int64_t>(grid.case_count()));
  f.set_attribute("threads", static_cast<std::int64_t>(threads));
  f.set_attribute("options_given", std::string_view(options_given));
  f.set_attribute("options_used", std::string_view(options_used));
  f.set_attribute("start_utc", std::string_view(utc_now()));
  f.set_attribute("completed", std::int64_t{0});
  const io::Group g = io::Group::create(f, "grid");
  std::string order;
  for (const SweepAxis& a : grid.axes()) {
    io::Dataset::create<double>(g, a.name, std::span<const double>(a.values), {a.units, "values of axis " + a.name});
    order += (order.empty() ? "" : "\n") + a.name;
  }
  g.set_attribute("axis_order", std::string_view(order));
  const std::vector<io::ColumnSpec> cols = sweep_columns(grid);
  io::ColumnTable table = io::ColumnTable::create(f, "cases", cols, sweep_chunking());
  f.start_swmr_write();
  return SweepWriter(path, std::move(f), std::move(table), grid, 0);
}

void require_sweep_file(const io::File& f, const std::string& context) {
  const auto is = [&](const char* name, const char* value) {
    return f.has_attribute(name) && f.attribute<std::string>(name) == value;
  };
  if (!is("creator", "THEO") || !is("file_kind", "sweep")) throw ConfigError(context + ": not a THEO sweep file");
}

SweepWriter SweepWriter::resume(const std::filesystem::path& path, const Study& study, const SweepGrid& grid) {
  const std::string p = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw ConfigError(p + ": --resume: no such file");
  io::File f = io::File::open(path, io::FileMode::recover_write);
  require_sweep_file(f, p + ": --resume");
  const auto attr = [&](const char* name) { return f.attribute<std::string>(name); };
  const std::int64_t version = f.attribute<std::int64_t>("format_version");
  if (version != kSweepFormatVersion) {
    throw ConfigError(p + ": --resume: format_version " + std::to_string(version) + ", this THEO writes " +
                      std::to_string(kSweepFormatVersion));
  }
  if (attr("fingerprint") != sweep_fingerprint(study, grid)) {
    throw ConfigError(p + ": --resume: the file belongs to another study or grid (study '" + attr("study_name") +
                      "' from " + attr("study_file") + "); start a new file or use the same study and --set");
  }
  if (f.attribute<std::int64_t>("completed") != 0) {
    throw ConfigError(p + ": --resume: the sweep is already complete");
  }
  io::ColumnTable table = io::ColumnTable::open(f, "cases", sweep_columns(grid));
  // Committed rows: the prefix of case_index that reads 0, 1, 2, ... (written last per block).
  const std::vector<std::int64_t> index = table.column(kCaseIndex).read<std::int64_t>();
  std::uint64_t rows = 0;
  while (rows < index.size() && index[rows] == static_cast<std::int64_t>(rows)) ++rows;
  rows = std::min<std::uint64_t>(rows, table.rows());
  table.truncate(rows);
  f.start_swmr_write();
  return SweepWriter(path, std::move(f), std::move(table), grid, rows);
}

void SweepWriter::append(const SweepBlock& block) {
  const auto cols = result_columns();
  const std::size_t n_axes = grid_->axes().size();
  const auto put = [this](std::size_t k, auto value) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    chunk_bytes_[k].insert(chunk_bytes_[k].end(), p, p + sizeof(value));
  };
  for (std::size_t i = 0; i < block.results.size(); ++i) {
    const std::uint64_t index = block.first_case + i;
    const std::vector<double> values = grid_->values(index);
    for (std::size_t k = 0; k < n_axes; ++k) put(k, values[k]);
    for (std::size_t j = 0; j < cols.size(); ++j) {
      const double v = cols[j].get(block.results[i]);
      switch (cols[j].kind) {
        case ColumnKind::Real: put(n_axes + j, v); break;
        case ColumnKind::Integer: put(n_axes + j, static_cast<std::int64_t>(v)); break;
        case ColumnKind::Flag: put(n_axes + j, static_cast<std::int8_t>(v)); break;
      }
    }
    put(chunk_bytes_.size() - 1, static_cast<std::int64_t>(index));
    ++unflushed_;
    if (chunk_rows() == kFlushRows) submit_complete_chunk();
  }
  const auto now = std::chrono::steady_clock::now();
  if (unflushed_ > 0 && std::chrono::duration<double>(now - last_flush_).count() >= kFlushSeconds) flush();
}

std::uint64_t SweepWriter::chunk_rows() const { return chunk_bytes_.back().size() / 8; }

namespace {

/// Encodes every column of a chunk (each padded to a whole chunk), columns in parallel.
void encode(std::vector<std::vector<std::uint8_t>>& encoded, const std::vector<std::vector<std::uint8_t>>& raw,
            const std::vector<std::size_t>& element_size) {
  encoded.resize(raw.size());
  oneapi::tbb::parallel_for(std::size_t{0}, raw.size(), [&](std::size_t k) {
    std::vector<std::uint8_t> whole(kFlushRows * element_size[k], 0);
    std::copy(raw[k].begin(), raw[k].end(), whole.begin());
    shuffle_deflate(whole, element_size[k], kDeflateLevel, encoded[k]);
  });
}

}  // namespace

SweepWriter::~SweepWriter() {
  if (compressing_) compressing_->wait();
}

void SweepWriter::write_chunk(const Chunk& c) {
  const hsize_t extent = c.offset + c.rows;
  const hsize_t offset = c.offset;
  for (std::size_t k = 0; k < c.encoded.size(); ++k) {
    const io::Dataset& d = table_->column(table_->columns()[k].name);
    if (H5Dset_extent(d.id(), &extent) < 0) d.fail("extend to " + std::to_string(extent) + " rows");
    if (H5Dwrite_chunk(d.id(), H5P_DEFAULT, 0, &offset, c.encoded[k].size(), c.encoded[k].data()) < 0) {
      d.fail("write chunk at row " + std::to_string(offset));
    }
  }
  table_->flush();
  rows_ = extent;
}

void SweepWriter::submit_complete_chunk() {
  write_pending();
  pending_ = std::make_unique<Chunk>();
  pending_->offset = chunk_start_;
  pending_->rows = kFlushRows;
  pending_->raw = std::move(chunk_bytes_);
  chunk_bytes_.assign(pending_->raw.size(), {});
  chunk_start_ += kFlushRows;
  if (!compressing_) compressing_ = std::make_unique<oneapi::tbb::task_group>();
  Chunk* c = pending_.get();
  const std::vector<std::size_t> sizes = element_size_;
  compressing_->run([c, sizes] { encode(c->encoded, c->raw, sizes); });
}

void SweepWriter::write_pending() {
  if (!pending_) return;
  const auto t0 = std::chrono::steady_clock::now();
  compressing_->wait();
  write_chunk(*pending_);
  unflushed_ -= std::min<std::uint64_t>(unflushed_, pending_->rows);
  pending_.reset();
  // Rows just became visible: the timed flush (which rewrites a partial chunk, leaving its old
  // copy as dead space in the file) is only needed when no chunk completes for a second.
  last_flush_ = std::chrono::steady_clock::now();
  write_seconds_ += std::chrono::duration<double>(last_flush_ - t0).count();
  sync_if_due();
}

void SweepWriter::flush() {
  write_pending();
  const auto t0 = std::chrono::steady_clock::now();
  if (chunk_rows() > 0 && rows_ < chunk_start_ + chunk_rows()) {
    // The partial chunk: rewritten whole at every timed flush until it completes.
    Chunk c;
    c.offset = chunk_start_;
    c.rows = chunk_rows();
    encode(c.encoded, chunk_bytes_, element_size_);
    write_chunk(c);
  }
  unflushed_ = 0;
  last_flush_ = std::chrono::steady_clock::now();
  write_seconds_ += std::chrono::duration<double>(last_flush_ - t0).count();
  sync_if_due();
}

void SweepWriter::sync_if_due() {
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_sync_).count() < kSyncSeconds) return;
  // Power loss: push the flushed rows to the disk, not just the page cache.
  void* handle = nullptr;
  if (H5Fget_vfd_handle(file_->id(), H5P_DEFAULT, &handle) >= 0 && handle) fsync(*static_cast<int*>(handle));
  last_sync_ = std::chrono::steady_clock::now();
}

void SweepWriter::finish(bool completed, double wall_time_s) {
  flush();
  table_.reset();
  file_->close();
  file_.reset();
  set_root_attributes(path_, [&](const io::File& f) {
    f.set_attribute("end_utc", std::string_view(utc_now()));
    f.set_attribute("completed", std::int64_t{completed ? 1 : 0});
    f.set_attribute("wall_time_s", wall_time_s);
  });
}

const std::vector<double>& SweepRows::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return columns[i];
  }
  throw ConfigError("sweep file: no column " + name);
}

std::vector<std::string> sweep_column_names(const io::File& file) {
  // Column order: the axes (from the grid text), the result columns, case_index.
  std::vector<std::string> names;
  std::istringstream is(file.attribute<std::string>("grid"));
  for (std::string line; std::getline(is, line);) {
    if (!line.empty()) names.push_back(line.substr(0, line.find(" [")));
  }
  for (const ResultColumn& c : result_columns()) names.push_back(c.name);
  names.push_back(kCaseIndex);
  return names;
}

std::uint64_t sweep_row_count(const io::File& file) {
  const io::Group g = io::Group::open(file, "cases");
  std::uint64_t n = UINT64_MAX;
  for (const std::string& name : sweep_column_names(file)) n = std::min<std::uint64_t>(n, io::Dataset::open(g, name).size());
  return n;
}

SweepRows read_sweep_rows(const io::File& file, const std::vector<std::string>& names, std::uint64_t offset,
                          std::uint64_t count) {
  SweepRows rows;
  rows.names = names;
  const io::Group g = io::Group::open(file, "cases");
  for (const std::string& name : names) {
    const io::Dataset d = io::Dataset::open(g, name);
    std::vector<double> v;
    switch (d.element_type()) {
      case io::ElementType::float64: v = d.read<double>(offset, count); break;
      case io::ElementType::int64: for (auto x : d.read<std::int64_t>(offset, count)) v.push_back(double(x)); break;
      case io::ElementType::int8: for (auto x : d.read<std::int8_t>(offset, count)) v.push_back(double(x)); break;
      default: throw ConfigError(file.file_path() + ": /cases/" + name + ": unexpected element type");
    }
    rows.columns.push_back(std::move(v));
  }
  return rows;
}

SweepRows read_sweep_rows(const io::File& file) {
  return read_sweep_rows(file, sweep_column_names(file), 0, sweep_row_count(file));
}

namespace {

/// The recorded resolved study lists [sweep.axes] in key order, but read_sweep_spec enumerates the
/// axes in the order their keys appear (the study's order). Re-key the axes in the file's grid
/// order (/grid axis_order) so the rebuilt study enumerates the same cases as the file's rows.
void order_sweep_axes(toml::table& root, const io::File& file) {
  toml::table* sweep = root["sweep"].as_table();
  toml::table* axes = sweep ? (*sweep)["axes"].as_table() : nullptr;
  if (!axes || !file.contains("grid")) return;
  const io::Group grid = io::Group::open(file, "grid");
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

Study study_from_sweep_file(const io::File& file) {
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
