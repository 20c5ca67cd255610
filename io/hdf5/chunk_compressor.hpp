#pragma once
/// Encodes one chunk exactly as HDF5's shuffle + deflate filter pipeline would (H5Z shuffle, then
/// zlib compress2), so the sweep writer can compress chunks on worker threads in parallel and hand
/// them to H5Dwrite_chunk; every HDF5 reader decodes them with the standard filters.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace theo::hdf5 {

/// Shuffles `bytes` (elements of `element_size` bytes) and deflates them at `level` into `out`.
void shuffle_deflate(std::span<const std::uint8_t> bytes, std::size_t element_size, int level,
                     std::vector<std::uint8_t>& out);

/// The inverse (for tests): inflates, then unshuffles.
std::vector<std::uint8_t> inflate_unshuffle(std::span<const std::uint8_t> encoded, std::size_t element_size,
                                            std::size_t decoded_bytes);

}  // namespace theo::hdf5
