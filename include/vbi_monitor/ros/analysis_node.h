// vbi_analysis: free-decay windows of a sensor stream -> filters, FFT, modal comparison.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include <deque>
#include <set>
#include <string>
#include <vector>

#include "vbi_monitor/ModalComparison.h"
#include "vbi_monitor/ModalFrequencies.h"
#include "vbi_monitor/PassageEvent.h"
#include "vbi_monitor/core/signal/free_decay_detector.h"
#include "vbi_monitor/core/signal/sample_buffer.h"
#include "vbi_monitor/core/monitoring/sequence_gap_counter.h"

namespace vbi_ros {

struct AnalysisParameters {
  std::string sensor = "midspan";
  std::string quantity = "velocity";  ///< velocity | acceleration
  double window = 10.0;               ///< s, free-decay window length (the paper: 10 s)
  double decay_delay = 0.5;           ///< s after the last axle has left
  double highpass_hz = 0.5;
  double lowpass_hz = 20.0;
  int filter_order = 4;
  double tolerance = 0.01;            ///< relative, for the verdict
  int max_peaks = 3;
  double min_frequency = 0.3;         ///< Hz, peak search band
  double max_frequency = 0.0;         ///< Hz, 0: the low-pass cut-off
  double max_gap = 0.05;              ///< s, longer gaps refuse a window
  double buffer = 120.0;              ///< s of history kept
  int exit_after = 0;                 ///< shut down after this many comparisons (0: never)
  bool detect_free_decay = true;      ///< without passage events, find windows from the signal
  double detector_trigger = 1e-6;     ///< RMS (signal units) that counts as vibration
  double max_abs_value = 1000.0;      ///< m/s or m/s^2: larger samples are a sensor fault, rejected
};

class AnalysisNode {
 public:
  AnalysisNode(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  struct Window {
    std::uint32_t passage_id;
    double start, end;  // s (ROS time)
  };
  void onVelocity(const geometry_msgs::Vector3Stamped::ConstPtr& m);
  void onImu(const sensor_msgs::Imu::ConstPtr& m);
  void onSample(const std_msgs::Header& header, double value);
  void resolved(std::uint32_t passage_id);
  /// A comparison message with the window's identity filled in.
  vbi_monitor::ModalComparison comparisonFor(const Window& w) const;
  void onEvent(const vbi_monitor::PassageEvent::ConstPtr& m);
  void onModal(const vbi_monitor::ModalFrequencies::ConstPtr& m);
  void analyse(const Window& w);
  void discard(const Window& w, const std::string& reason);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, pnh_;
  AnalysisParameters p_;
  vbi::SampleBuffer buffer_;
  vbi::FreeDecayDetector detector_;
  std::deque<Window> pending_;
  std::vector<double> model_frequencies_;
  std::vector<std::string> model_descriptions_;
  std::vector<double> model_amplitudes_;  ///< each mode's shape at this node's sensor, if known
  bool events_seen_ = false;
  ros::Subscriber sample_sub_, event_sub_, modal_sub_;
  ros::Publisher comparison_pub_, highpass_pub_, lowpass_pub_, spectrum_pub_;
  diagnostic_updater::Updater updater_;
  ros::WallTimer diagnostics_timer_;  // diagnostics go on when the stream stops
  long windows_analysed_ = 0, windows_discarded_ = 0, verdicts_failed_ = 0;
  std::string last_discard_, last_verdict_;
  double last_stamp_ = -1.0;
  vbi::SequenceGapCounter sequence_;
  std::set<std::uint32_t> resolved_;  ///< recent passages with a result (analysed or discarded)
  long passages_interrupted_ = 0;
};

}  // namespace vbi_ros
