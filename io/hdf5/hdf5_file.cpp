#include "io/hdf5/hdf5_file.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "io/hdf5/hdf5_error.hpp"

namespace theo::hdf5 {

namespace {

/// File access properties: the HDF5 1.10 format both as minimum and maximum (SWMR needs it).
Handle new_access_properties(const std::string& path) {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  if (!fapl || H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110) < 0)
    detail::throw_h5_error(path, "/", "set up file access properties");
  return fapl;
}

/// Group (and root group) creation properties: track and index link creation order.
Handle new_group_properties(hid_t list_class, const std::string& path, const std::string& group) {
  Handle gcpl(H5Pcreate(list_class));
  if (!gcpl ||
      H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED) < 0)
    detail::throw_h5_error(path, group, "set up group creation properties");
  return gcpl;
}

const char* describe(FileMode mode) {
  switch (mode) {
    case FileMode::read_only: return "open file read-only";
    case FileMode::read_write: return "open file for writing";
    case FileMode::swmr_read: return "open file for SWMR reading";
    case FileMode::recover_write: return "open file for writing after an interrupted run";
  }
  return "open file";
}

/// "/flight (group), /flight/time_s (dataset), /cases: attribute 'note'": the groups, datasets,
/// named datatypes and attributes still open through `file` (not the file itself), or "".
std::string open_objects(hid_t file) {
  constexpr unsigned kTypes = H5F_OBJ_DATASET | H5F_OBJ_GROUP | H5F_OBJ_DATATYPE | H5F_OBJ_ATTR | H5F_OBJ_LOCAL;
  const ssize_t count = H5Fget_obj_count(file, kTypes);
  if (count <= 0) return "";
  std::vector<hid_t> ids(static_cast<std::size_t>(count));
  const ssize_t listed = H5Fget_obj_ids(file, kTypes, ids.size(), ids.data());
  std::string out;
  for (ssize_t i = 0; i < listed; ++i) {
    const hid_t id = ids[static_cast<std::size_t>(i)];
    const auto path = [](hid_t object) {
      std::string text(static_cast<std::size_t>(std::max<ssize_t>(H5Iget_name(object, nullptr, 0), 0)), '\0');
      H5Iget_name(object, text.data(), text.size() + 1);
      return text;
    };
    const auto attribute_name = [](hid_t attr) {
      std::string text(static_cast<std::size_t>(std::max<ssize_t>(H5Aget_name(attr, 0, nullptr), 0)), '\0');
      H5Aget_name(attr, text.size() + 1, text.data());
      return text;
    };
    const H5I_type_t type = H5Iget_type(id);
    if (!out.empty()) out += ", ";
    if (type == H5I_ATTR) {
      out += path(id) + ": attribute '" + attribute_name(id) + "'";
    } else {
      out += path(id) + (type == H5I_GROUP ? " (group)" : type == H5I_DATASET ? " (dataset)" : " (datatype)");
    }
  }
  return out;
}

}  // namespace

File File::create(const std::filesystem::path& path) {
  detail::quiet_hdf5_errors();
  const std::string name = path.string();
  const Handle fcpl = new_group_properties(H5P_FILE_CREATE, name, "/");
  const Handle fapl = new_access_properties(name);
  Handle file(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()));
  if (!file) detail::throw_h5_error(name, "/", "create file");
  return File(std::move(file), name, "/");
}

File File::open(const std::filesystem::path& path, FileMode mode) {
  detail::quiet_hdf5_errors();
  const std::string name = path.string();
  const bool write = mode == FileMode::read_write || mode == FileMode::recover_write;
  const unsigned flags = write                         ? H5F_ACC_RDWR
                         : mode == FileMode::swmr_read ? H5F_ACC_RDONLY | H5F_ACC_SWMR_READ
                                                       : H5F_ACC_RDONLY;
  const Handle fapl = new_access_properties(name);
  if (mode == FileMode::recover_write) {
    // HDF5 1.10's file-access property behind `h5clear -s` (H5F_ACS_CLEAR_STATUS_FLAGS_NAME).
    hbool_t clear = 1;
    if (H5Pexist(fapl.get(), "clear_status_flags") <= 0 ||
        H5Pset(fapl.get(), "clear_status_flags", &clear) < 0) {
      detail::throw_h5_error(name, "/", "set clear_status_flags for recovery");
    }
  }
  Handle file(H5Fopen(name.c_str(), flags, fapl.get()));
  if (!file) detail::throw_h5_error(name, "/", describe(mode));
  if (mode == FileMode::recover_write && H5Fincrement_filesize(file.get(), 0) < 0) {
    // A killed SWMR writer leaves the superblock's end-of-allocation at its value when SWMR
    // writing started, before every later chunk: objects past it read as "addr overflow" and
    // closing would truncate the file there. Raise it to the end of file (`h5clear --increment=0`).
    detail::throw_h5_error(name, "/", "raise the end of allocation to the end of file for recovery");
  }
  return File(std::move(file), name, "/");
}

void File::start_swmr_write() {
  if (H5Fstart_swmr_write(id()) < 0) fail("start SWMR writing");
}

void File::flush() const {
  if (H5Fflush(id(), H5F_SCOPE_GLOBAL) < 0) fail("flush");
}

void File::close() {
  if (!handle()) return;
  flush();
  // HDF5 keeps a file open until its last object closes, so a Group or Dataset that outlives
  // close() would delay the real close (and any error it reports) to an unchecked destructor.
  if (const std::string open = open_objects(id()); !open.empty()) {
    throw std::logic_error(file_path() + ": File::close() with objects of the file still open: " + open +
                           " (a programming error: destroy them before closing the file)");
  }
  if (handle().close() < 0) fail("close");
}

Group Group::create(const Location& parent, const std::string& path) {
  const std::string name = parent.child_path(path);
  detail::require_not_swmr_writing(parent, "create group '" + path + "'");
  const Handle lcpl = detail::new_link_properties(parent);
  const Handle gcpl = new_group_properties(H5P_GROUP_CREATE, parent.file_path(), name);
  Handle group(H5Gcreate2(parent.id(), path.c_str(), lcpl.get(), gcpl.get(), H5P_DEFAULT));
  if (!group) detail::throw_h5_error(parent.file_path(), name, "create group");
  return Group(std::move(group), parent.file_path(), name);
}

Group Group::open(const Location& parent, const std::string& path) {
  const std::string name = parent.child_path(path);
  Handle group(H5Gopen2(parent.id(), path.c_str(), H5P_DEFAULT));
  if (!group) detail::throw_h5_error(parent.file_path(), name, "open group");
  return Group(std::move(group), parent.file_path(), name);
}

}  // namespace theo::hdf5
