#include "io/hdf5/hdf5_dataset.hpp"

#include <limits>
#include <stdexcept>

#include "io/hdf5/hdf5_error.hpp"

namespace theo::hdf5 {

namespace {

std::string rows_text(hsize_t begin, hsize_t end) {
  return "rows [" + std::to_string(begin) + ", " + std::to_string(end) + ")";
}

/// Creates dataset `name` below `parent` and returns its handle (H5Error on failure).
Handle new_dataset(const Location& parent, const std::string& name, hid_t file_type, hid_t space,
                   hid_t dcpl) {
  detail::require_not_swmr_writing(parent, "create dataset '" + name + "'");
  const Handle lcpl = detail::new_link_properties(parent);
  Handle dataset(H5Dcreate2(parent.id(), name.c_str(), file_type, space, lcpl.get(), dcpl,
                            H5P_DEFAULT));
  if (!dataset) detail::throw_h5_error(parent.file_path(), parent.child_path(name), "create dataset");
  return dataset;
}

/// The creation properties of an extendible dataset of `type`.
Handle new_chunked_properties(const Location& parent, const std::string& name, ElementType type,
                              const Chunking& chunking) {
  const auto fail = [&](const std::string& what) {
    detail::throw_h5_error(parent.file_path(), parent.child_path(name), what);
  };
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  if (!dcpl) fail("create dataset properties");
  if (H5Pset_chunk(dcpl.get(), 1, &chunking.rows) < 0)
    fail("set chunk size " + std::to_string(chunking.rows));
  if (chunking.shuffle && H5Pset_shuffle(dcpl.get()) < 0) fail("set shuffle filter");
  if (chunking.deflate_level != 0 &&
      H5Pset_deflate(dcpl.get(), static_cast<unsigned>(chunking.deflate_level)) < 0)
    fail("set deflate level " + std::to_string(chunking.deflate_level));
  if (type == ElementType::float64) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (H5Pset_fill_value(dcpl.get(), H5T_NATIVE_DOUBLE, &nan) < 0) fail("set fill value");
  }
  return dcpl;
}

/// The HDF5 file type THEO stores `type` as; caller owns the result only for strings.
hid_t file_type_of(ElementType type) {
  switch (type) {
    case ElementType::float64: return Element<double>::file_type();
    case ElementType::int64: return Element<std::int64_t>::file_type();
    case ElementType::int32: return Element<std::int32_t>::file_type();
    case ElementType::int8: return Element<std::int8_t>::file_type();
    case ElementType::string: break;
  }
  return H5I_INVALID_HID;
}

}  // namespace

Dataset Dataset::create_whole(const Location& parent, const std::string& name, hid_t file_type,
                              hsize_t rows, const DatasetInfo& info) {
  const Handle space(H5Screate_simple(1, &rows, nullptr));
  if (!space) detail::throw_h5_error(parent.file_path(), parent.child_path(name), "create dataspace");
  const detail::Classified c = detail::classify(file_type);
  Dataset d(new_dataset(parent, name, file_type, space.get(), H5P_DEFAULT), parent.file_path(),
            parent.child_path(name), c.type);
  d.set_attribute("units", info.units);
  d.set_attribute("description", info.description);
  return d;
}

Dataset Dataset::create(const Location& parent, const std::string& name,
                        std::span<const std::string> values, const DatasetInfo& info) {
  const Handle type(detail::new_utf8_string_type());
  if (!type) detail::throw_h5_error(parent.file_path(), parent.child_path(name), "create string type");
  Dataset d = create_whole(parent, name, type.get(), values.size(), info);
  std::vector<const char*> pointers;
  pointers.reserve(values.size());
  for (const std::string& s : values) pointers.push_back(s.c_str());
  d.write_all(type.get(), pointers.data(), pointers.size());
  return d;
}

Dataset Dataset::create_extendible(const Location& parent, const std::string& name,
                                   ElementType type, const Chunking& chunking,
                                   const DatasetInfo& info) {
  if (type == ElementType::string)
    throw std::invalid_argument(parent.child_path(name) +
                                ": extendible string datasets are not supported");
  const hsize_t zero = 0;
  const hsize_t unlimited = H5S_UNLIMITED;
  const Handle space(H5Screate_simple(1, &zero, &unlimited));
  if (!space) detail::throw_h5_error(parent.file_path(), parent.child_path(name), "create dataspace");
  const Handle dcpl = new_chunked_properties(parent, name, type, chunking);
  Dataset d(new_dataset(parent, name, file_type_of(type), space.get(), dcpl.get()),
            parent.file_path(), parent.child_path(name), type);
  d.set_attribute("units", info.units);
  d.set_attribute("description", info.description);
  return d;
}

Dataset Dataset::open(const Location& parent, const std::string& name) {
  const std::string path = parent.child_path(name);
  Handle dataset(H5Dopen2(parent.id(), name.c_str(), H5P_DEFAULT));
  if (!dataset) detail::throw_h5_error(parent.file_path(), path, "open dataset");
  const Handle type(H5Dget_type(dataset.get()));
  const Handle space(H5Dget_space(dataset.get()));
  if (!type || !space) detail::throw_h5_error(parent.file_path(), path, "open dataset");
  const detail::Classified c = detail::classify(type.get());
  if (!c.known) throw H5Error(parent.file_path(), path, "open dataset", "unsupported element type");
  if (H5Sget_simple_extent_ndims(space.get()) != 1)
    throw H5Error(parent.file_path(), path, "open dataset", "not one-dimensional");
  return Dataset(std::move(dataset), parent.file_path(), path, c.type);
}

hsize_t Dataset::size() const {
  const Handle space(H5Dget_space(id()));
  hsize_t rows = 0;
  if (!space || H5Sget_simple_extent_dims(space.get(), &rows, nullptr) < 0) fail("get size");
  return rows;
}

void Dataset::write_all(hid_t memory_type, const void* data, hsize_t rows) const {
  if (rows > 0 && H5Dwrite(id(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail("write " + rows_text(0, rows));
}

void Dataset::append_raw(ElementType type, hid_t memory_type, const void* data, hsize_t rows) {
  if (type != type_)
    throw std::invalid_argument(name() + ": cannot append " + std::string(to_string(type)) +
                                " values to a " + std::string(to_string(type_)) + " dataset");
  if (rows == 0) return;
  const hsize_t begin = size();
  const hsize_t end = begin + rows;
  if (H5Dset_extent(id(), &end) < 0) fail("extend to " + std::to_string(end) + " rows");
  const Handle file_space(H5Dget_space(id()));
  const Handle memory_space(H5Screate_simple(1, &rows, nullptr));
  if (!file_space || !memory_space ||
      H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &begin, nullptr, &rows, nullptr) < 0 ||
      H5Dwrite(id(), memory_type, memory_space.get(), file_space.get(), H5P_DEFAULT, data) < 0) {
    try {
      fail("write " + rows_text(begin, end));
    } catch (...) {
      H5Dset_extent(id(), &begin);  // best effort: keep the committed length honest
      throw;
    }
  }
}

void Dataset::read_raw(hid_t memory_type, hsize_t offset, hsize_t rows, void* data) const {
  const hsize_t stored = size();
  if (offset > stored || rows > stored - offset)
    throw H5Error(file_path(), name(), "read " + rows_text(offset, offset + rows),
                  "only " + std::to_string(stored) + " rows stored");
  if (rows == 0) return;
  const Handle file_space(H5Dget_space(id()));
  const Handle memory_space(H5Screate_simple(1, &rows, nullptr));
  if (!file_space || !memory_space ||
      H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &offset, nullptr, &rows, nullptr) < 0 ||
      H5Dread(id(), memory_type, memory_space.get(), file_space.get(), H5P_DEFAULT, data) < 0)
    fail("read " + rows_text(offset, offset + rows));
}

std::vector<std::string> Dataset::read_strings() const {
  const Handle type(H5Dget_type(id()));
  if (!type || H5Tget_class(type.get()) != H5T_STRING)
    throw H5Error(file_path(), name(), "read strings", "not a string dataset");
  std::vector<std::string> values;
  const auto read = [&](hid_t memory, void* buffer) {
    return H5Dread(id(), memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
  };
  if (detail::read_strings(type.get(), size(), read, values) < 0) fail("read strings");
  return values;
}

void Dataset::truncate(hsize_t rows) {
  if (H5Dset_extent(id(), &rows) < 0) fail("truncate to " + std::to_string(rows) + " rows");
}

void Dataset::flush() const {
  if (H5Dflush(id()) < 0) fail("flush");
}

void Dataset::refresh() {
  if (H5Drefresh(id()) < 0) fail("refresh");
}

Handle Dataset::creation_properties() const {
  Handle dcpl(H5Dget_create_plist(id()));
  if (!dcpl) fail("get creation properties");
  return dcpl;
}

}  // namespace theo::hdf5
