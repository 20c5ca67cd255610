/// The sweep writer's own shuffle + deflate must produce what HDF5's filters decode: round trip
/// here, and tests/test_sweep_cli.py reads whole sweep files through h5py and h5dump.
#include <catch2/catch.hpp>
#include <cstring>
#include <random>

#include "io/hdf5/chunk_compressor.hpp"

TEST_CASE("shuffle+deflate round-trips doubles, int64 and int8 chunks", "[hdf5][sweep]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (std::size_t element : {std::size_t{1}, std::size_t{8}}) {
    std::vector<std::uint8_t> bytes(4096 * element);
    for (std::size_t i = 0; i < 4096; ++i) {
      const double v = element == 8 ? u(rng) : double(i % 7);
      if (element == 8) {
        std::memcpy(&bytes[i * 8], &v, 8);
      } else {
        bytes[i] = static_cast<std::uint8_t>(v);
      }
    }
    std::vector<std::uint8_t> encoded;
    theo::hdf5::shuffle_deflate(bytes, element, 1, encoded);
    CHECK(theo::hdf5::inflate_unshuffle(encoded, element, bytes.size()) == bytes);
  }
}

TEST_CASE("shuffle groups byte planes: a constant column compresses to a few bytes", "[hdf5][sweep]") {
  std::vector<std::uint8_t> bytes(4096 * 8);
  const double v = 7782.0571;
  for (std::size_t i = 0; i < 4096; ++i) std::memcpy(&bytes[i * 8], &v, 8);
  std::vector<std::uint8_t> encoded;
  theo::hdf5::shuffle_deflate(bytes, 8, 1, encoded);
  // 8 byte planes of 4096 equal bytes each: deflate's run-length limit (258) bounds the size.
  CHECK(encoded.size() < 400);
}
