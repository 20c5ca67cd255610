#pragma once
/// `Handle`: the move-only owner of one HDF5 identifier (file, group, dataset, attribute,
/// dataspace, datatype or property list). It closes the identifier with the close function of its
/// kind when it goes out of scope. Never wrap a predefined identifier such as H5T_NATIVE_DOUBLE.
#include <hdf5.h>

#include <utility>

namespace theo::hdf5 {

class Handle {
 public:
  Handle() noexcept = default;
  /// Takes ownership of `id` (a negative id gives an empty handle).
  explicit Handle(hid_t id) noexcept : id_(id) {}
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      close();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { close(); }

  hid_t get() const noexcept { return id_; }
  explicit operator bool() const noexcept { return id_ >= 0; }

  /// Closes now (no-op when empty) and returns HDF5's status: negative means the close failed, which
  /// for a file can mean unwritten data (File::close reports it; the destructor cannot).
  herr_t close() noexcept;

 private:
  static herr_t close_id(hid_t id) noexcept;
  hid_t id_ = H5I_INVALID_HID;
};

}  // namespace theo::hdf5
