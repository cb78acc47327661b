// Finds the end of forced vibration in a sensor stream from the signal alone (no passage
// events), e.g. a real sensor's recording: a block-RMS envelope (about each block's mean, so a
// constant offset such as gravity in an accelerometer's specific force does not count) rises
// when a train arrives and the forced phase is taken to end when it has fallen below
// `decay_ratio` of its peak.
#pragma once

#include <optional>

namespace vbi {

struct FreeDecayDetectorOptions {
  double block_seconds = 0.5;  ///< RMS block length
  double trigger_rms = 1e-6;   ///< absolute RMS that counts as vibration (signal units)
  double trigger_ratio = 4.0;  ///< a passage starts when RMS exceeds this x the quiet floor
  double decay_ratio = 0.5;    ///< forced phase ends when RMS falls below this x its peak
};

class FreeDecayDetector {
 public:
  explicit FreeDecayDetector(const FreeDecayDetectorOptions& o = {});
  /// Feeds one sample (t in s, strictly increasing). Returns the start time of a free decay when
  /// the end of a forced phase has just been recognised.
  std::optional<double> push(double t, double v);
  /// True while a forced phase (a passage) is in progress.
  bool forced() const { return forced_; }
  /// Time a new forced phase last began (to discard windows it overlaps).
  double lastForcedStart() const { return forced_start_; }

 private:
  FreeDecayDetectorOptions o_;
  double block_start_ = 0.0, sum_ = 0.0, sum2_ = 0.0;
  long n_ = 0;
  bool started_ = false, forced_ = false;
  double floor_ = -1.0, peak_ = 0.0, forced_start_ = -1e300;
};

}  // namespace vbi
