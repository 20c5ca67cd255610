#pragma once
/// Every recorded field of a FlightResult as bit patterns (NaN payloads included), for tests that
/// require two flights to agree bit for bit.
#include <bit>
#include <cstdint>
#include <vector>

#include "engine/flight/flight_result.hpp"
#include "engine/flight/flight_result_columns.hpp"

namespace theo_test {

inline std::vector<std::uint64_t> result_bits(const theo::FlightResult& r) {
  std::vector<std::uint64_t> out;
  for (const theo::ResultColumn& c : theo::result_columns()) out.push_back(std::bit_cast<std::uint64_t>(c.get(r)));
  out.push_back(static_cast<std::uint64_t>(r.status));
  out.push_back(static_cast<std::uint64_t>(r.target_class));
  return out;
}

}  // namespace theo_test
