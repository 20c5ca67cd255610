#pragma once
/// The warnings of a loaded study (io/study/study.hpp: implausible values, inherited sweep axes),
/// one "theo: warning: ..." line each on `err`: printed as soon as the study is loaded, before
/// anything is flown, and never a reason to stop.
#include <ostream>

#include "io/study/study.hpp"

namespace theo::cli {

inline void print_warnings(const Study& study, std::ostream& err) {
  for (const std::string& w : study.warnings) err << "theo: warning: " << w << "\n";
}

}  // namespace theo::cli
