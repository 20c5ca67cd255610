#include "engine/models/pitch_program.hpp"

namespace theo {

std::vector<PitchEvent> PitchProgram::events() const {
  std::vector<PitchEvent> all{primary};
  all.insert(all.end(), secondary.begin(), secondary.end());
  return all;
}

int PitchProgram::first_overlap() const {
  double end = primary.end_s();
  for (std::size_t i = 0; i < secondary.size(); ++i) {
    if (secondary[i].start_s < end) return static_cast<int>(i);
    end = secondary[i].end_s();
  }
  return -1;
}

}  // namespace theo
