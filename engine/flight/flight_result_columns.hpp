#pragma once
/// The per-flight record as named columns (name, units, description, type, accessor), described
/// once for every writer: sweep HDF5 tables, CSV export, `theo fly --json`.
#include <span>

#include "engine/flight/flight_result.hpp"

namespace theo {

enum class ColumnKind : std::int8_t { Real, Integer, Flag };

struct ResultColumn {
  const char* name;
  const char* units;
  const char* description;
  ColumnKind kind;
  double (*get)(const FlightResult&);
};

std::span<const ResultColumn> result_columns();

}  // namespace theo
