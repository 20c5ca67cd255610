#pragma once
/// One flown trajectory's time history as CSV (`theo fly --csv`): a `#` line with every column's
/// units, the column names (engine/flight/flight_history.hpp), one row per sample, each number
/// written exactly (engine/core/number_text.hpp). No HDF5: a single flight written as CSV needs none.
#include <filesystem>

#include "engine/flight/flight_history.hpp"

namespace theo {

void write_history_csv(const std::filesystem::path& path, const FlightHistory& history);

}  // namespace theo
