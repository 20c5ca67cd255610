#include "io/hdf5_file.hpp"

#include "io/hdf5_error.hpp"

namespace theo::io {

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

}  // namespace theo::io
