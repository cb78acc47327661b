#include "vbi_monitor/core/signal/free_decay_detector.h"

#include <algorithm>
#include <cmath>

namespace vbi {

FreeDecayDetector::FreeDecayDetector(const FreeDecayDetectorOptions& o) : o_(o) {}

std::optional<double> FreeDecayDetector::push(double t, double v) {
  if (!started_) {
    started_ = true;
    block_start_ = t;
  }
  std::optional<double> result;
  if (t >= block_start_ + o_.block_seconds && n_ > 0) {
    // About the block's mean: a constant offset (gravity in a specific force, a sensor bias)
    // is no vibration.
    const double mean = sum_ / n_;
    const double rms = std::sqrt(std::max(0.0, sum2_ / n_ - mean * mean));
    const double floor = floor_ < 0.0 ? rms : floor_;
    if (!forced_) {
      if (rms > o_.trigger_rms && rms > o_.trigger_ratio * floor) {
        forced_ = true;
        peak_ = rms;
        forced_start_ = block_start_;
      } else {
        floor_ = floor_ < 0.0 ? rms : std::min(floor_, rms);
      }
    } else if (candidate_) {
      if (rms > (1.0 + o_.rise_tolerance) * previous_rms_) {
        candidate_ = false;  // it rose again: still forced (another car, another span)
        peak_ = std::max(peak_, rms);
      } else {
        previous_rms_ = rms;
        ++held_;
      }
    } else {
      peak_ = std::max(peak_, rms);
      if (rms < o_.decay_ratio * peak_) {
        candidate_ = true;
        candidate_time_ = t;
        previous_rms_ = rms;
        held_ = 0;
      }
    }
    if (forced_ && candidate_ && held_ >= o_.hold_blocks) {
      forced_ = candidate_ = false;
      floor_ = previous_rms_;  // a new passage must rise well above the decaying response
      result = candidate_time_;
    }
    block_start_ = t;
    sum_ = sum2_ = 0.0;
    n_ = 0;
  }
  sum_ += v;
  sum2_ += v * v;
  ++n_;
  return result;
}

}  // namespace vbi
