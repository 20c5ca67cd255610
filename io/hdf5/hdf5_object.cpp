#include "io/hdf5/hdf5_object.hpp"

#include "io/hdf5/hdf5_error.hpp"
#include "io/hdf5/hdf5_types.hpp"

namespace theo::hdf5 {

namespace {

/// A dataspace holding one value, or a 1-D one of `n` values; caller owns it.
hid_t new_space(hsize_t n, bool scalar) {
  return scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
}

}  // namespace

void Object::fail(const std::string& operation) const {
  detail::throw_h5_error(file_, name_, operation);
}

void Object::write_attribute(const std::string& attr, hid_t file_type, hid_t memory_type,
                             hid_t space, const void* data) const {
  const std::string what = "write attribute '" + attr + "'";
  detail::require_not_swmr_writing(*this, what);
  const htri_t exists = H5Aexists(id(), attr.c_str());
  if (exists < 0 || (exists > 0 && H5Adelete(id(), attr.c_str()) < 0)) fail(what);
  const Handle attribute(H5Acreate2(id(), attr.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT));
  if (!attribute) fail(what);
  if (data != nullptr && H5Awrite(attribute.get(), memory_type, data) < 0) fail(what);
}

void Object::set_attribute(const std::string& attr, std::string_view value) const {
  const Handle type(detail::new_utf8_string_type());
  const Handle space(new_space(1, true));
  if (!type || !space) fail("write attribute '" + attr + "'");
  const std::string text(value);  // NUL-terminated copy
  const char* pointer = text.c_str();
  write_attribute(attr, type.get(), type.get(), space.get(), &pointer);
}

void Object::set_attribute(const std::string& attr, double value) const {
  const Handle space(new_space(1, true));
  if (!space) fail("write attribute '" + attr + "'");
  write_attribute(attr, Element<double>::file_type(), Element<double>::memory_type(), space.get(),
                  &value);
}

void Object::set_attribute(const std::string& attr, std::int64_t value) const {
  const Handle space(new_space(1, true));
  if (!space) fail("write attribute '" + attr + "'");
  write_attribute(attr, Element<std::int64_t>::file_type(), Element<std::int64_t>::memory_type(),
                  space.get(), &value);
}

void Object::set_attribute(const std::string& attr, std::span<const double> values) const {
  const Handle space(new_space(values.size(), false));
  if (!space) fail("write attribute '" + attr + "'");
  write_attribute(attr, Element<double>::file_type(), Element<double>::memory_type(), space.get(),
                  values.empty() ? nullptr : values.data());
}

bool Object::has_attribute(const std::string& attr) const {
  const htri_t exists = H5Aexists(id(), attr.c_str());
  if (exists < 0) fail("look up attribute '" + attr + "'");
  return exists > 0;
}

Handle Object::open_attribute(const std::string& attr) const {
  Handle attribute(H5Aopen(id(), attr.c_str(), H5P_DEFAULT));
  if (!attribute) fail("open attribute '" + attr + "'");
  return attribute;
}

namespace {

/// Number of values in attribute `a`'s dataspace, or -1.
hssize_t value_count(hid_t a) {
  const Handle space(H5Aget_space(a));
  return space ? H5Sget_simple_extent_npoints(space.get()) : -1;
}

}  // namespace

template <>
std::string Object::attribute<std::string>(const std::string& attr) const {
  const std::string what = "read string attribute '" + attr + "'";
  const Handle a = open_attribute(attr);
  const Handle type(H5Aget_type(a.get()));
  if (!type) fail(what);
  if (H5Tget_class(type.get()) != H5T_STRING || value_count(a.get()) != 1)
    throw H5Error(file_path(), name(), what, "not a single string");
  std::vector<std::string> text;
  const auto read = [&](hid_t memory, void* buffer) { return H5Aread(a.get(), memory, buffer); };
  if (detail::read_strings(type.get(), 1, read, text) < 0) fail(what);
  return text.front();
}

template <class T>
T Object::attribute(const std::string& attr) const {
  static_assert(Numeric<T>, "attribute<T>: std::string, double, std::int64_t or std::vector<double>");
  const std::string what = "read " + std::string(to_string(Element<T>::type)) + " attribute '" +
                           attr + "'";
  const Handle a = open_attribute(attr);
  if (value_count(a.get()) != 1) throw H5Error(file_path(), name(), what, "not a single value");
  T value{};
  if (H5Aread(a.get(), Element<T>::memory_type(), &value) < 0) fail(what);
  return value;
}
template double Object::attribute<double>(const std::string&) const;
template std::int64_t Object::attribute<std::int64_t>(const std::string&) const;

template <>
std::vector<double> Object::attribute<std::vector<double>>(const std::string& attr) const {
  const std::string what = "read float64 array attribute '" + attr + "'";
  const Handle a = open_attribute(attr);
  const hssize_t n = value_count(a.get());
  if (n < 0) fail(what);
  std::vector<double> values(static_cast<std::size_t>(n));
  if (n > 0 && H5Aread(a.get(), Element<double>::memory_type(), values.data()) < 0) fail(what);
  return values;
}

std::string Location::child_path(std::string_view relative) const {
  if (relative.starts_with('/')) return std::string(relative);
  std::string path = name();
  if (path != "/") path += '/';
  path += relative;
  return path;
}

bool Location::contains(const std::string& relative) const {
  // H5Lexists fails (rather than answering false) when an intermediate group is missing, so
  // test each prefix in turn.
  for (std::size_t end = relative.find('/', 1);; end = relative.find('/', end + 1)) {
    const std::string prefix = relative.substr(0, end);
    const htri_t exists = H5Lexists(id(), prefix.c_str(), H5P_DEFAULT);
    if (exists < 0) fail("look up '" + prefix + "'");
    if (exists == 0) return false;
    if (end == std::string::npos) return true;
  }
}

std::vector<std::string> Location::dataset_names() const {
  std::vector<std::string> names;
  // A negative return stops the iteration and makes H5Literate fail.
  const auto each = [](hid_t group, const char* link, const H5L_info_t*, void* data) -> herr_t {
    const hid_t object = H5Oopen(group, link, H5P_DEFAULT);
    if (object < 0) return -1;
    if (H5Iget_type(object) == H5I_DATASET) static_cast<std::vector<std::string>*>(data)->emplace_back(link);
    return H5Oclose(object);
  };
  hsize_t next = 0;
  if (H5Literate(id(), H5_INDEX_CRT_ORDER, H5_ITER_INC, &next, each, &names) < 0) fail("list the datasets");
  return names;
}

namespace detail {

Handle new_link_properties(const Object& context) {
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  if (!lcpl || H5Pset_create_intermediate_group(lcpl.get(), 1) < 0 ||
      H5Pset_char_encoding(lcpl.get(), H5T_CSET_UTF8) < 0)
    context.fail("set up link creation properties");
  return lcpl;
}

void require_not_swmr_writing(const Object& context, const std::string& operation) {
  const Handle file(H5Iget_file_id(context.id()));
  unsigned intent = 0;
  if (!file || H5Fget_intent(file.get(), &intent) < 0) context.fail(operation);
  if ((intent & H5F_ACC_SWMR_WRITE) != 0)
    throw H5Error(context.file_path(), context.name(), operation,
                  "file is in SWMR write mode; create groups, datasets and attributes before "
                  "start_swmr_write");
}

}  // namespace detail
}  // namespace theo::hdf5
