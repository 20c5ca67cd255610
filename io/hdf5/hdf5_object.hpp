#pragma once
/// `Object`: anything in an HDF5 file that carries attributes (the file's root group, a group, a
/// dataset), remembering the file path and its own HDF5 path so every error can name both.
/// `Location`: an Object that can hold children (File or Group).
///
/// Attribute representation (chosen so h5py, MATLAB h5readatt, HDFView and h5dump read them
/// without help): strings are scalar variable-length UTF-8 strings (what h5py itself writes; h5py
/// returns `str`), numbers are scalar IEEE float64 / little-endian int64, arrays are 1-D float64.
/// Writing an existing attribute replaces it. SWMR readers cannot follow new objects or
/// attributes, so once File::start_swmr_write has been called, creating them throws H5Error.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/hdf5/hdf5_handle.hpp"

namespace theo::hdf5 {

class Object {
 public:
  hid_t id() const noexcept { return handle_.get(); }
  /// The file's path as given when it was opened.
  const std::string& file_path() const noexcept { return file_; }
  /// This object's HDF5 path ("/" for the file itself).
  const std::string& name() const noexcept { return name_; }

  /// Writes attribute `attr` (replacing an existing one). Pass integers as std::int64_t.
  void set_attribute(const std::string& attr, std::string_view value) const;
  void set_attribute(const std::string& attr, double value) const;
  void set_attribute(const std::string& attr, std::int64_t value) const;
  void set_attribute(const std::string& attr, std::span<const double> values) const;

  bool has_attribute(const std::string& attr) const;
  /// Reads attribute `attr` as T: std::string (variable or fixed length), double, std::int64_t
  /// (any stored numeric type HDF5 converts) or std::vector<double>. Throws H5Error if missing.
  template <class T>
  T attribute(const std::string& attr) const;

  /// Throws H5Error naming this file and object: "`operation` failed: <HDF5's reason>".
  [[noreturn]] void fail(const std::string& operation) const;

 protected:
  Object(Handle handle, std::string file, std::string name)
      : handle_(std::move(handle)), file_(std::move(file)), name_(std::move(name)) {}
  Handle& handle() noexcept { return handle_; }

 private:
  void write_attribute(const std::string& attr, hid_t file_type, hid_t memory_type, hid_t space,
                       const void* data) const;
  Handle open_attribute(const std::string& attr) const;

  Handle handle_;
  std::string file_;
  std::string name_;
};

class Location : public Object {
 public:
  /// The HDF5 path of `relative` below this location (absolute paths are returned unchanged).
  std::string child_path(std::string_view relative) const;
  /// Whether a link `relative` ("a/b/c" allowed) exists below this location.
  bool contains(const std::string& relative) const;
  /// The names of the datasets directly below this location, in the order they were created
  /// (THEO's groups track it: a table's columns come back in its order).
  std::vector<std::string> dataset_names() const;

 protected:
  using Object::Object;
};

template <>
std::string Object::attribute<std::string>(const std::string& attr) const;
template <>
std::vector<double> Object::attribute<std::vector<double>>(const std::string& attr) const;
extern template double Object::attribute<double>(const std::string& attr) const;
extern template std::int64_t Object::attribute<std::int64_t>(const std::string& attr) const;

namespace detail {
/// Link-creation properties THEO uses everywhere: create missing intermediate groups, UTF-8 names.
Handle new_link_properties(const Object& context);
/// Throws H5Error ("`operation` failed: file is in SWMR write mode ...") if `context`'s file is
/// being written in SWMR mode, where new groups, datasets and attributes are not allowed.
void require_not_swmr_writing(const Object& context, const std::string& operation);
}  // namespace detail

}  // namespace theo::hdf5
