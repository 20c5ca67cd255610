#include "io/hdf5/hdf5_types.hpp"

#include "io/hdf5/hdf5_handle.hpp"

namespace theo::hdf5 {

std::string_view to_string(ElementType type) noexcept {
  switch (type) {
    case ElementType::float64: return "float64";
    case ElementType::int64: return "int64";
    case ElementType::int32: return "int32";
    case ElementType::int8: return "int8";
    case ElementType::string: return "string";
  }
  return "unknown";
}

namespace detail {

Classified classify(hid_t file_type) noexcept {
  const std::size_t size = H5Tget_size(file_type);
  switch (H5Tget_class(file_type)) {
    case H5T_FLOAT:
      if (size == 8) return {true, ElementType::float64};
      break;
    case H5T_INTEGER:
      if (H5Tget_sign(file_type) != H5T_SGN_2) break;
      if (size == 8) return {true, ElementType::int64};
      if (size == 4) return {true, ElementType::int32};
      if (size == 1) return {true, ElementType::int8};
      break;
    case H5T_STRING: return {true, ElementType::string};
    default: break;
  }
  return {};
}

hid_t new_utf8_string_type() noexcept {
  const hid_t type = H5Tcopy(H5T_C_S1);
  if (type < 0) return type;
  if (H5Tset_size(type, H5T_VARIABLE) < 0 || H5Tset_cset(type, H5T_CSET_UTF8) < 0) {
    H5Tclose(type);
    return H5I_INVALID_HID;
  }
  return type;
}

}  // namespace detail
}  // namespace theo::hdf5

namespace theo::hdf5::detail {

herr_t read_strings(hid_t file_type, std::size_t count,
                    const std::function<herr_t(hid_t, void*)>& read,
                    std::vector<std::string>& out) {
  out.clear();
  const htri_t variable = H5Tis_variable_str(file_type);
  if (variable < 0) return -1;
  const Handle memory(H5Tcopy(file_type));
  if (!memory) return -1;
  if (variable > 0) {
    std::vector<char*> pointers(count, nullptr);
    if (count > 0 && read(memory.get(), pointers.data()) < 0) return -1;
    for (char* p : pointers) {
      out.emplace_back(p != nullptr ? p : "");
      H5free_memory(p);
    }
    return 0;
  }
  const std::size_t width = H5Tget_size(file_type);
  std::vector<char> buffer(count * width);
  if (count > 0 && read(memory.get(), buffer.data()) < 0) return -1;
  const bool space_padded = H5Tget_strpad(file_type) == H5T_STR_SPACEPAD;
  for (std::size_t i = 0; i < count; ++i) {
    std::string_view s(buffer.data() + i * width, width);
    s = s.substr(0, s.find('\0'));
    if (space_padded) s = s.substr(0, s.find_last_not_of(' ') + 1);
    out.emplace_back(s);
  }
  return 0;
}

}  // namespace theo::hdf5::detail
