#include "io/hdf5/hdf5_handle.hpp"

#include "io/hdf5/hdf5_library.hpp"

namespace theo::hdf5 {

herr_t Handle::close() noexcept {
  if (id_ < 0) return 0;
  const hid_t id = std::exchange(id_, H5I_INVALID_HID);
  const herr_t rc = close_id(id);
  // The last handle of a file (file, group or dataset) closes the file: any failure may be that.
  if (rc < 0) record_failed_close();
  return rc;
}

herr_t Handle::close_id(hid_t id) noexcept {
  switch (H5Iget_type(id)) {
    case H5I_FILE: return H5Fclose(id);
    case H5I_GROUP: return H5Gclose(id);
    case H5I_DATASET: return H5Dclose(id);
    case H5I_ATTR: return H5Aclose(id);
    case H5I_DATASPACE: return H5Sclose(id);
    case H5I_DATATYPE: return H5Tclose(id);
    case H5I_GENPROP_LST: return H5Pclose(id);
    default: return H5Idec_ref(id) < 0 ? -1 : 0;
  }
}

}  // namespace theo::hdf5
