#include "engine/models/pitch_program.hpp"

#include <algorithm>

namespace theo {

std::vector<PitchEvent> PitchProgram::events(double final_burnout_s) const {
  std::vector<PitchEvent> all{primary};
  all.insert(all.end(), secondary.begin(), secondary.end());
  for (PitchEvent& e : all) {
    if (!e.until_burnout) continue;
    e.duration_s = std::max(0.0, final_burnout_s - e.start_s);
    e.until_burnout = false;
  }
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
