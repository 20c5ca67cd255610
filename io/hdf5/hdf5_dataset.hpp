#pragma once
/// `Dataset`: a 1-D HDF5 dataset of one ElementType, with `units` and `description` string
/// attributes. Two shapes:
///  - whole datasets, written once at creation (time histories): contiguous, unfiltered;
///  - extendible datasets (sweep result columns): chunked, unlimited length, optional byte
///    shuffle + deflate, grown with append(). Float64 ones use NaN as fill value, so rows that were
///    allocated but never written (a crash mid-append) read as NaN rather than as plausible zeros.
/// Writing requires the dataset's own element type (no silent conversion); reading converts to any
/// numeric T HDF5 can convert to.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "io/hdf5/hdf5_object.hpp"
#include "io/hdf5/hdf5_types.hpp"

namespace theo::hdf5 {

/// The attributes every THEO dataset carries.
struct DatasetInfo {
  std::string units;        ///< e.g. "m", "m/s", "1" for dimensionless, "" for labels
  std::string description;  ///< one line for a human reading the file
};

/// Storage of an extendible dataset.
struct Chunking {
  hsize_t rows = 4096;    ///< rows per chunk (HDF5's unit of I/O and compression)
  int deflate_level = 4;  ///< zlib level 1-9; 0 = no compression
  bool shuffle = true;    ///< byte-shuffle before deflate (much better ratios on numbers)
};

class Dataset : public Object {
 public:
  /// Creates a whole dataset `name` below `parent` holding `values`.
  template <Numeric T>
  static Dataset create(const Location& parent, const std::string& name, std::span<const T> values,
                        const DatasetInfo& info) {
    Dataset d = create_whole(parent, name, Element<T>::file_type(), values.size(), info);
    d.write_all(Element<T>::memory_type(), values.data(), values.size());
    return d;
  }
  /// Creates a whole dataset of variable-length UTF-8 strings.
  static Dataset create(const Location& parent, const std::string& name,
                        std::span<const std::string> values, const DatasetInfo& info);
  /// Creates an empty extendible dataset of numeric `type`.
  static Dataset create_extendible(const Location& parent, const std::string& name,
                                   ElementType type, const Chunking& chunking,
                                   const DatasetInfo& info);
  /// Opens existing 1-D dataset `name` below `parent`.
  static Dataset open(const Location& parent, const std::string& name);

  ElementType element_type() const noexcept { return type_; }
  /// Current number of rows (for a SWMR reader: as of the last refresh()).
  hsize_t size() const;

  /// Grows an extendible dataset by `values.size()` rows and writes them. T must be the dataset's
  /// element type (std::invalid_argument otherwise). On failure the old length is restored if
  /// HDF5 allows it.
  template <Numeric T>
  void append(std::span<const T> values) {
    append_raw(Element<T>::type, Element<T>::memory_type(), values.data(), values.size());
  }
  /// Reads rows [offset, offset + count); H5Error if beyond size().
  template <Numeric T>
  std::vector<T> read(hsize_t offset, hsize_t count) const {
    std::vector<T> values(count);
    read_raw(Element<T>::memory_type(), offset, count, values.data());
    return values;
  }
  /// Reads every row.
  template <Numeric T>
  std::vector<T> read() const {
    return read<T>(0, size());
  }
  /// Reads every row of a string dataset (variable or fixed length).
  std::vector<std::string> read_strings() const;

  /// Sets the length to `rows` (shrinking drops the tail; growing adds fill values).
  void truncate(hsize_t rows);
  /// Writes this dataset's buffered data and metadata to disk (SWMR writer).
  void flush() const;
  /// Re-reads this dataset's metadata, e.g. its length (SWMR reader).
  void refresh();
  /// The creation property list (layout, chunk size, filters), for inspection.
  Handle creation_properties() const;

 private:
  Dataset(Handle handle, std::string file, std::string name, ElementType type)
      : Object(std::move(handle), std::move(file), std::move(name)), type_(type) {}
  static Dataset create_whole(const Location& parent, const std::string& name, hid_t file_type,
                              hsize_t rows, const DatasetInfo& info);
  void write_all(hid_t memory_type, const void* data, hsize_t rows) const;
  void append_raw(ElementType type, hid_t memory_type, const void* data, hsize_t rows);
  void read_raw(hid_t memory_type, hsize_t offset, hsize_t rows, void* data) const;

  ElementType type_;
};

}  // namespace theo::hdf5
