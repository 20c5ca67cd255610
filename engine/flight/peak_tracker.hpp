#pragma once
/// Running maximum of a sampled quantity, refined between samples: when three consecutive samples
/// of one smooth segment bracket a peak, the parabola through them gives its value and instant
/// (error O(h^3) instead of O(h^2) for the bare samples). Never refined across a discontinuity:
/// the flight starts a new segment at every event.
#include <limits>

namespace theo {

class PeakTracker {
 public:
  void new_segment() { n_ = 0; }
  void add(double t, double v) {
    if (v > best_) {
      best_ = v;
      best_t_ = t;
    }
    if (n_ == 3) {
      t_[0] = t_[1], v_[0] = v_[1];
      t_[1] = t_[2], v_[1] = v_[2];
      n_ = 2;
    }
    t_[n_] = t;
    v_[n_] = v;
    ++n_;
    if (n_ == 3 && v_[1] >= v_[0] && v_[1] >= v_[2] && v_[1] > 0) refine();
  }
  /// Maximum value seen (0 if none).
  double value() const { return best_; }
  /// When it occurred (NaN if never positive).
  double time() const { return best_t_; }

 private:
  void refine() {
    // Vertex of the parabola through (t0,v0), (t1,v1), (t2,v2).
    const double d0 = t_[0] - t_[1], d2 = t_[2] - t_[1];
    const double s0 = (v_[0] - v_[1]) / d0, s2 = (v_[2] - v_[1]) / d2;
    const double curvature = (s2 - s0) / (d2 - d0);  // = a in v = v1 + b dt + a dt^2
    if (!(curvature < 0)) return;
    const double b = s0 - curvature * d0;
    const double dt = -b / (2 * curvature);
    if (dt < d0 || dt > d2) return;
    const double peak = v_[1] + b * dt + curvature * dt * dt;
    if (peak > best_) {
      best_ = peak;
      best_t_ = t_[1] + dt;
    }
  }
  double best_ = 0.0, best_t_ = std::numeric_limits<double>::quiet_NaN();
  double t_[3]{}, v_[3]{};
  int n_ = 0;
};

}  // namespace theo
