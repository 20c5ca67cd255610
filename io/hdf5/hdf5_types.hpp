#pragma once
/// Element types THEO stores in HDF5 datasets, and the mapping from C++ element types to HDF5
/// memory and file types. Files are always little-endian IEEE/two's complement, whatever the host.
/// Booleans and small flags are stored as int8 (0/1): h5py, MATLAB and HDFView all read int8,
/// whereas HDF5 has no portable bool type.
#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace theo::hdf5 {

enum class ElementType { float64, int64, int32, int8, string };

/// "float64", "int64", "int32", "int8" or "string", for messages.
std::string_view to_string(ElementType type) noexcept;

/// C++ element type ↔ HDF5 types; specialised for double, std::int64_t, std::int32_t, std::int8_t.
template <class T>
struct Element;

template <>
struct Element<double> {
  static constexpr ElementType type = ElementType::float64;
  static hid_t memory_type() { return H5T_NATIVE_DOUBLE; }
  static hid_t file_type() { return H5T_IEEE_F64LE; }
};
template <>
struct Element<std::int64_t> {
  static constexpr ElementType type = ElementType::int64;
  static hid_t memory_type() { return H5T_NATIVE_INT64; }
  static hid_t file_type() { return H5T_STD_I64LE; }
};
template <>
struct Element<std::int32_t> {
  static constexpr ElementType type = ElementType::int32;
  static hid_t memory_type() { return H5T_NATIVE_INT32; }
  static hid_t file_type() { return H5T_STD_I32LE; }
};
template <>
struct Element<std::int8_t> {
  static constexpr ElementType type = ElementType::int8;
  static hid_t memory_type() { return H5T_NATIVE_INT8; }
  static hid_t file_type() { return H5T_STD_I8LE; }
};

/// A numeric element type THEO stores: one with an Element specialisation.
template <class T>
concept Numeric = requires { Element<T>::type; };

}  // namespace theo::hdf5

namespace theo::hdf5::detail {

/// The element type of an HDF5 file datatype, or false in `known` for types THEO does not store
/// (unsigned integers, other widths, compounds...).
struct Classified {
  bool known = false;
  ElementType type = ElementType::float64;
};
Classified classify(hid_t file_type) noexcept;

/// A new variable-length UTF-8 string datatype (THEO's string representation; caller owns it).
hid_t new_utf8_string_type() noexcept;

/// Reads `count` strings stored as `file_type` (variable or fixed length, any charset) through
/// `read(memory_type, buffer)`, i.e. H5Aread or H5Dread. Returns a negative status on failure.
herr_t read_strings(hid_t file_type, std::size_t count,
                    const std::function<herr_t(hid_t, void*)>& read, std::vector<std::string>& out);

}  // namespace theo::hdf5::detail
