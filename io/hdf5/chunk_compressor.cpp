#include "io/hdf5/chunk_compressor.hpp"

#include <zlib.h>

#include <stdexcept>

namespace theo::hdf5 {

void shuffle_deflate(std::span<const std::uint8_t> bytes, std::size_t s, int level, std::vector<std::uint8_t>& out) {
  const std::size_t n = bytes.size() / s;
  std::vector<std::uint8_t> shuffled(bytes.size());
  // H5Z shuffle: byte b of element i goes to position b * n + i (a trailing partial element,
  // impossible here, would be copied unchanged).
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t b = 0; b < s; ++b) shuffled[b * n + i] = bytes[i * s + b];
  }
  uLongf size = compressBound(static_cast<uLong>(shuffled.size()));
  out.resize(size);
  if (compress2(out.data(), &size, shuffled.data(), static_cast<uLong>(shuffled.size()), level) != Z_OK) {
    throw std::runtime_error("zlib compress2 failed");
  }
  out.resize(size);
}

std::vector<std::uint8_t> inflate_unshuffle(std::span<const std::uint8_t> encoded, std::size_t s,
                                            std::size_t decoded_bytes) {
  std::vector<std::uint8_t> shuffled(decoded_bytes);
  uLongf size = static_cast<uLongf>(decoded_bytes);
  if (uncompress(shuffled.data(), &size, encoded.data(), static_cast<uLong>(encoded.size())) != Z_OK ||
      size != decoded_bytes) {
    throw std::runtime_error("zlib uncompress failed");
  }
  std::vector<std::uint8_t> out(decoded_bytes);
  const std::size_t n = decoded_bytes / s;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t b = 0; b < s; ++b) out[i * s + b] = shuffled[b * n + i];
  }
  return out;
}

}  // namespace theo::hdf5
