#pragma once
/// `File` and `Group`: opening, creating and navigating HDF5 files.
///
/// Format: files are created (and opened for writing) with library-version bounds pinned to the
/// HDF5 1.10 format, which SWMR requires. Readers need HDF5 >= 1.10 (h5py >= 2.5 built on 1.10,
/// MATLAB R2021b+, HDFView 3); pinning (rather than "latest") keeps it so if THEO is later built
/// against a newer HDF5. Groups track link creation order, so h5py and HDFView list children in
/// the order THEO wrote them.
///
/// SWMR: the writer creates every group, dataset and attribute, then calls start_swmr_write(), then
/// only appends to existing datasets and flushes. Readers open with FileMode::swmr_read and call
/// Dataset::refresh() / ColumnTable::refresh() to see new rows.
///
/// Not thread-safe (Debian's HDF5 is the serial build): use one thread for all HDF5 calls.
#include <filesystem>
#include <string>

#include "io/hdf5/hdf5_object.hpp"

namespace theo::hdf5 {

enum class FileMode {
  read_only,   ///< plain read
  read_write,  ///< modify an existing file (resume a sweep); SWMR writing can be started later
  swmr_read,   ///< read while another process writes it in SWMR mode
  /// read_write on a file whose writer died (kill -9, power loss): clears the superblock's
  /// "open for writing" status flag first, as `h5clear -s` does, so the file can be resumed.
  recover_write,
};

class File : public Location {
 public:
  /// Creates `path`, replacing an existing file. Throws H5Error (e.g. missing directory, no
  /// permission) naming the path.
  static File create(const std::filesystem::path& path);
  /// Opens an existing file. Throws H5Error if it is missing or not an HDF5 file.
  static File open(const std::filesystem::path& path, FileMode mode);

  /// Switches a file opened for writing to SWMR mode; from now on only existing datasets can be
  /// extended and written (creating groups, datasets or attributes throws H5Error).
  void start_swmr_write();
  /// Writes all buffered data and metadata to disk (the point a SWMR reader can see them).
  void flush() const;
  /// Flushes and closes, reporting failures (e.g. disk full) as H5Error; the destructor closes
  /// silently. Every Group, Dataset and attribute opened through this file must be destroyed
  /// first: one still open throws std::logic_error naming it (a programming error; the file stays
  /// open, flushed, until this File is destroyed).
  void close();

 private:
  using Location::Location;
};

class Group : public Location {
 public:
  /// Creates group `path` below `parent`, creating missing intermediate groups.
  static Group create(const Location& parent, const std::string& path);
  /// Opens existing group `path` below `parent`.
  static Group open(const Location& parent, const std::string& path);

 private:
  using Location::Location;
};

}  // namespace theo::hdf5
