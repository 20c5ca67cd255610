#pragma once
/// Plain byte encoding for handing values between processes of one run (MPI ranks, tools/mpi/): numbers
/// in the machine's own representation, because every rank runs the same binary on the same
/// architecture (a cluster's nodes); vectors and text length-prefixed. Reading past the end throws.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace theo::run {

class ByteWriter {
 public:
  /// Any trivially copyable value (numbers, enums, plain structs such as FlightResult), as its bytes.
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof value);
  }
  template <class T>
  void put_vector(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(values.size());
    const auto* p = reinterpret_cast<const std::uint8_t*>(values.data());
    bytes_.insert(bytes_.end(), p, p + values.size() * sizeof(T));
  }
  void put_text(std::string_view text) {
    put<std::uint64_t>(text.size());
    bytes_.insert(bytes_.end(), text.begin(), text.end());
  }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  /// `what` names the message in errors ("optimizer run output").
  ByteReader(const std::vector<std::uint8_t>& bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
  }
  template <class T>
  std::vector<T> get_vector() {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<T> values(count(sizeof(T)));
    if (!values.empty()) std::memcpy(values.data(), take(values.size() * sizeof(T)), values.size() * sizeof(T));
    return values;
  }
  std::string get_text() {
    const std::size_t n = count(1);
    const auto* p = reinterpret_cast<const char*>(take(n));
    return std::string(p, n);
  }
  bool at_end() const { return at_ == bytes_.size(); }

 private:
  /// A length prefix, checked against what is left (a corrupt length must not allocate wildly).
  std::size_t count(std::size_t element_bytes) {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / element_bytes) throw std::runtime_error(what_ + ": truncated");
    return static_cast<std::size_t>(n);
  }
  const std::uint8_t* take(std::size_t n) {
    if (n > bytes_.size() - at_) throw std::runtime_error(what_ + ": truncated");
    const std::uint8_t* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  const std::vector<std::uint8_t>& bytes_;
  std::string what_;
  std::size_t at_ = 0;
};

/// A plain value (a task's input: trivially copyable) as a message of its own bytes, and back; the
/// message must hold exactly one (`what` names it in errors).
template <class T>
std::vector<std::uint8_t> encode_plain(const T& value) {
  ByteWriter w;
  w.put(value);
  return w.take();
}
template <class T>
T decode_plain(const std::vector<std::uint8_t>& bytes, const char* what) {
  ByteReader r(bytes, what);
  const T value = r.get<T>();
  if (!r.at_end()) throw std::runtime_error(std::string(what) + ": trailing bytes");
  return value;
}

}  // namespace theo::run
