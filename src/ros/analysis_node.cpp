#include "vbi_monitor/ros/analysis_node.h"

#include <cmath>
#include <sstream>

#include "vbi_monitor/ModalComparison.h"
#include "vbi_monitor/SignalWindow.h"
#include "vbi_monitor/Spectrum.h"
#include "vbi_monitor/core/signal/butterworth.h"
#include "vbi_monitor/core/signal/modal_identification.h"
#include "vbi_monitor/ros/message_conversion.h"
#include "vbi_monitor/ros/parameters.h"

namespace vbi_ros {

AnalysisNode::AnalysisNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  using vbi::Range;
  p_.sensor = stringParam(pnh_, "sensor", p_.sensor);
  p_.quantity = stringParam(pnh_, "quantity", p_.quantity);
  if (p_.quantity != "velocity" && p_.quantity != "acceleration") {
    throw std::runtime_error("parameter " + paramName(pnh_, "quantity") + " = '" + p_.quantity +
                             "': accepted velocity or acceleration");
  }
  p_.window = numberParam(pnh_, "window", p_.window, Range{0.5, 3600, true, true}, "s");
  p_.decay_delay = numberParam(pnh_, "decay_delay", p_.decay_delay, Range::nonNegative(), "s");
  p_.highpass_hz = numberParam(pnh_, "highpass_hz", p_.highpass_hz, Range::positive(), "Hz");
  p_.lowpass_hz = numberParam(pnh_, "lowpass_hz", p_.lowpass_hz,
                              Range{p_.highpass_hz, INFINITY, false, true}, "Hz");
  p_.filter_order = intParam(pnh_, "filter_order", p_.filter_order, 1, 16);
  p_.tolerance = numberParam(pnh_, "tolerance", p_.tolerance, Range{0, 1, false, true});
  p_.max_peaks = intParam(pnh_, "max_peaks", p_.max_peaks, 1, 50);
  p_.min_frequency = numberParam(pnh_, "min_frequency", p_.min_frequency, Range::nonNegative(), "Hz");
  p_.max_frequency = numberParam(pnh_, "max_frequency", p_.max_frequency, Range::nonNegative(), "Hz");
  p_.max_gap = numberParam(pnh_, "max_gap", p_.max_gap, Range::positive(), "s");
  p_.buffer = numberParam(pnh_, "buffer", p_.buffer, Range{p_.window + p_.decay_delay, 1e6, false, true}, "s");
  p_.exit_after = intParam(pnh_, "exit_after", 0, 0, 1000000);
  p_.detect_free_decay = boolParam(pnh_, "detect_free_decay", true);
  p_.detector_trigger = numberParam(pnh_, "detector_trigger", p_.detector_trigger, Range::positive());
  p_.max_abs_value = numberParam(pnh_, "max_abs_value", p_.max_abs_value, Range::positive(),
                                 "signal units");
  buffer_ = vbi::SampleBuffer(p_.buffer, p_.max_abs_value);
  vbi::FreeDecayDetectorOptions d;
  d.trigger_rms = p_.detector_trigger;
  detector_ = vbi::FreeDecayDetector(d);

  const std::string base = "sensors/" + p_.sensor + "/";
  if (p_.quantity == "velocity") {
    sample_sub_ = nh_.subscribe(base + "velocity", 10000, &AnalysisNode::onVelocity, this);
  } else {
    sample_sub_ = nh_.subscribe(base + "imu", 10000, &AnalysisNode::onImu, this);
  }
  event_sub_ = nh_.subscribe("passage_events", 100, &AnalysisNode::onEvent, this);
  modal_sub_ = nh_.subscribe("modal_frequencies", 1, &AnalysisNode::onModal, this);
  comparison_pub_ = nh_.advertise<vbi_monitor::ModalComparison>("analysis/modal_comparison", 10);
  highpass_pub_ = nh_.advertise<vbi_monitor::SignalWindow>("analysis/highpass", 10);
  lowpass_pub_ = nh_.advertise<vbi_monitor::SignalWindow>("analysis/lowpass", 10);
  spectrum_pub_ = nh_.advertise<vbi_monitor::Spectrum>("analysis/spectrum", 10);
  updater_.setHardwareID("vbi_analysis: " + p_.sensor);
  updater_.add("analysis", this, &AnalysisNode::diagnose);
  diagnostics_timer_ = nh_.createWallTimer(ros::WallDuration(0.25),
                                           [this](const ros::WallTimerEvent&) { updater_.update(); });
  ROS_INFO("vbi_analysis: %s of sensor '%s', %.3g s windows %.3g s after each passage",
           p_.quantity.c_str(), p_.sensor.c_str(), p_.window, p_.decay_delay);
}

void AnalysisNode::onVelocity(const geometry_msgs::Vector3Stamped::ConstPtr& m) {
  onSample(m->header, m->vector.z);
}

void AnalysisNode::onImu(const sensor_msgs::Imu::ConstPtr& m) {
  onSample(m->header, m->linear_acceleration.z);
}

void AnalysisNode::onSample(const std_msgs::Header& header, double value) {
  const double t = header.stamp.toSec();
  if (const auto lost = sequence_.push(header.seq)) {
    ROS_WARN_THROTTLE(5.0, "vbi_analysis: %lu sample(s) missing before seq %u (%.6f s); "
                      "counted on diagnostics", static_cast<unsigned long>(lost), header.seq, t);
  }
  const auto r = buffer_.push(t, value);
  if (r != vbi::SampleBuffer::PushResult::kAccepted) {
    const char* what = r == vbi::SampleBuffer::PushResult::kNonFinite ? "non-finite value"
                       : r == vbi::SampleBuffer::PushResult::kOutOfRange ? "value beyond ~max_abs_value"
                       : r == vbi::SampleBuffer::PushResult::kBackwards ? "stamp going backwards"
                                                                       : "duplicate stamp";
    ROS_WARN_THROTTLE(5.0, "vbi_analysis: rejected sample at %.6f s (%s); counted on diagnostics",
                      t, what);
    return;
  }
  last_stamp_ = t;
  if (p_.detect_free_decay && !events_seen_) {
    if (auto start = detector_.push(t, value)) {
      pending_.push_back({0, *start + p_.decay_delay, *start + p_.decay_delay + p_.window});
      ROS_INFO("vbi_analysis: free decay found from the signal at %.3f s", *start);
    }
  }
  while (!pending_.empty() && pending_.front().end <= t) {
    const Window w = pending_.front();
    pending_.pop_front();
    if (w.passage_id == 0 && detector_.lastForcedStart() > w.start &&
        detector_.lastForcedStart() < w.end) {
      discard(w, "a new forced vibration began inside the window");
      continue;
    }
    analyse(w);
  }
}

void AnalysisNode::onEvent(const vbi_monitor::PassageEvent::ConstPtr& m) {
  events_seen_ = true;
  const double t = m->header.stamp.toSec();
  using E = vbi_monitor::PassageEvent;
  if (m->event == E::LEFT) {
    pending_.push_back({m->passage_id, t + p_.decay_delay, t + p_.decay_delay + p_.window});
  } else if (m->event == E::INTERRUPTED) {
    ++passages_interrupted_;
    bool had_window = false;
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (it->passage_id == m->passage_id) {
        had_window = true;
        discard(*it, "passage interrupted: " + m->detail);
        it = pending_.erase(it);
      } else {
        ++it;
      }
    }
    // Interrupted before its free decay began (or its window was lost with a restart of this
    // node): it still gets a result, so no passage goes without one.
    if (!had_window && !resolved_.count(m->passage_id)) {
      discard({m->passage_id, t, t}, "passage interrupted before its free-decay window: " + m->detail);
    }
  } else if (m->event == E::ENTERED) {
    // A train on the bridge during a window means it is no free decay.
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (t < it->end) {
        discard(*it, "passage " + std::to_string(m->passage_id) + " entered at " +
                         std::to_string(t) + " s, inside the window");
        it = pending_.erase(it);
      } else {
        ++it;
      }
    }
  }
}

void AnalysisNode::onModal(const vbi_monitor::ModalFrequencies::ConstPtr& m) {
  model_frequencies_ = m->frequencies;
  model_descriptions_ = m->descriptions;
  model_amplitudes_.clear();
  const size_t ns = m->sensor_names.size();
  for (size_t k = 0; k < ns; ++k) {
    if (m->sensor_names[k] != p_.sensor) continue;
    if (m->sensor_amplitudes.size() != ns * m->frequencies.size()) break;
    for (size_t i = 0; i < m->frequencies.size(); ++i) {
      model_amplitudes_.push_back(m->sensor_amplitudes[i * ns + k]);
    }
  }
}

vbi_monitor::ModalComparison AnalysisNode::comparisonFor(const Window& w) const {
  vbi_monitor::ModalComparison c;
  c.header.stamp = ros::Time(w.end);
  c.sensor = p_.sensor;
  c.passage_id = w.passage_id;
  c.window_start = ros::Time(w.start);
  c.window_end = ros::Time(w.end);
  c.tolerance = p_.tolerance;
  return c;
}

void AnalysisNode::resolved(std::uint32_t passage_id) {
  if (passage_id == 0) return;
  resolved_.insert(passage_id);
  while (resolved_.size() > 1000) resolved_.erase(resolved_.begin());  // ids increase
}

void AnalysisNode::discard(const Window& w, const std::string& reason) {
  ++windows_discarded_;
  last_discard_ = reason;
  vbi_monitor::ModalComparison c = comparisonFor(w);
  c.within_tolerance = false;
  c.discarded = true;
  c.verdict = "DISCARDED: " + reason;
  comparison_pub_.publish(c);
  resolved(w.passage_id);
  ROS_WARN("vbi_analysis: window [%.3f, %.3f] s of passage %u discarded: %s", w.start, w.end,
           w.passage_id, reason.c_str());
}

void AnalysisNode::analyse(const Window& w) {
  const double interval = buffer_.medianInterval();
  if (!(interval > 0.0)) return discard(w, "no sample interval");
  const double fs = 1.0 / interval;
  Eigen::VectorXd x;
  std::string why;
  if (!buffer_.extract(w.start, w.end, fs, p_.max_gap, x, why)) return discard(w, why);
  if (p_.lowpass_hz >= 0.5 * fs || p_.highpass_hz >= 0.5 * fs) {
    return discard(w, "filter cut-offs must be below the Nyquist frequency " +
                          std::to_string(0.5 * fs) + " Hz");
  }
  Eigen::VectorXd hp, lp, band;
  try {
    const auto hs = vbi::designButterworth(p_.filter_order, p_.highpass_hz, fs, vbi::FilterType::kHighPass);
    const auto ls = vbi::designButterworth(p_.filter_order, p_.lowpass_hz, fs, vbi::FilterType::kLowPass);
    hp = vbi::zeroPhaseFilter(hs, x);
    lp = vbi::zeroPhaseFilter(ls, x);
    band = vbi::zeroPhaseFilter(ls, hp);
  } catch (const std::invalid_argument& e) {
    return discard(w, e.what());
  }
  vbi::ModalIdentificationOptions o;
  o.peaks.min_hz = std::max(p_.min_frequency, p_.highpass_hz);
  o.peaks.max_hz = p_.max_frequency > 0.0 ? p_.max_frequency : p_.lowpass_hz;
  o.peaks.max_peaks = p_.max_peaks;
  o.peaks.min_separation_hz = 2.0 / (w.end - w.start);
  vbi::AmplitudeSpectrum spec;
  std::vector<vbi::IdentifiedMode> modes;
  try {
    spec = vbi::amplitudeSpectrum(band, fs, o.spectrum);
    modes = vbi::identifyModes(spec, band, fs, o);
  } catch (const std::invalid_argument& e) {
    return discard(w, e.what());  // e.g. non-finite after filtering huge values
  }
  const auto matches = vbi::matchModes(modes, model_frequencies_, p_.tolerance, model_amplitudes_);

  const ros::Time t0(w.start), t1(w.end);
  auto window_msg = [&](const Eigen::VectorXd& s, const std::string& what) {
    vbi_monitor::SignalWindow m;
    m.header.stamp = t0;
    m.sensor = p_.sensor;
    m.quantity = p_.quantity + ", " + what;
    m.passage_id = w.passage_id;
    m.sample_rate = fs;
    m.samples.assign(s.data(), s.data() + s.size());
    return m;
  };
  std::ostringstream hpdesc, lpdesc;
  hpdesc << "high-pass " << p_.highpass_hz << " Hz (Butterworth order " << p_.filter_order << ", zero phase)";
  lpdesc << "low-pass " << p_.lowpass_hz << " Hz (Butterworth order " << p_.filter_order << ", zero phase)";
  highpass_pub_.publish(window_msg(hp, hpdesc.str()));
  lowpass_pub_.publish(window_msg(lp, lpdesc.str()));
  vbi_monitor::Spectrum sm;
  sm.header.stamp = t0;
  sm.sensor = p_.sensor;
  sm.passage_id = w.passage_id;
  sm.window_start = t0;
  sm.window_end = t1;
  for (size_t k = 0; k < spec.frequency_hz.size() && spec.frequency_hz[k] <= o.peaks.max_hz * 1.5; ++k) {
    sm.frequencies.push_back(spec.frequency_hz[k]);
    sm.amplitudes.push_back(spec.amplitude[k]);
  }
  spectrum_pub_.publish(sm);

  vbi_monitor::ModalComparison c = comparisonFor(w);
  for (const auto& m : matches) {
    c.identified_frequencies.push_back(m.identified.frequency_hz);
    // No NaN leaves the node: documented sentinels instead.
    c.damping_ratios.push_back(std::isfinite(m.identified.damping_ratio) ? m.identified.damping_ratio
                                                                         : -1.0);
    c.model_indices.push_back(m.model_index);
    c.model_frequencies.push_back(m.model_index >= 0 ? m.model_frequency_hz : 0.0);
    c.relative_errors.push_back(m.model_index >= 0 ? m.relative_error : 0.0);
  }
  std::ostringstream v;
  if (matches.empty()) {
    c.within_tolerance = false;
    v << "no spectral peak in [" << o.peaks.min_hz << ", " << o.peaks.max_hz << "] Hz";
  } else if (model_frequencies_.empty()) {
    c.within_tolerance = false;
    v << "identified " << matches[0].identified.frequency_hz
      << " Hz; no model frequencies received (modal_frequencies)";
  } else {
    const auto& m = matches[0];
    c.within_tolerance = m.within_tolerance;
    v << (m.within_tolerance ? "PASS" : "FAIL") << ": identified " << m.identified.frequency_hz
      << " Hz vs model mode " << m.model_index + 1 << " " << m.model_frequency_hz << " Hz";
    if (m.model_index < static_cast<int>(model_descriptions_.size())) {
      v << " (" << model_descriptions_[m.model_index] << ")";
    }
    v << ", error " << 100.0 * m.relative_error << " % (tolerance " << 100.0 * p_.tolerance
      << " %)";
    if (std::isfinite(m.identified.damping_ratio)) {
      v << ", damping " << 100.0 * m.identified.damping_ratio << " %";
    }
  }
  c.verdict = v.str();
  last_verdict_ = c.verdict;
  if (!c.within_tolerance) ++verdicts_failed_;
  comparison_pub_.publish(c);
  resolved(w.passage_id);
  ++windows_analysed_;
  ROS_INFO("vbi_analysis: passage %u, window [%.3f, %.3f] s: %s", w.passage_id, w.start, w.end,
           c.verdict.c_str());
  if (p_.exit_after > 0 && windows_analysed_ >= p_.exit_after) {
    ROS_INFO("vbi_analysis: %ld window(s) analysed, exiting as asked (~exit_after)",
             windows_analysed_);
    updater_.force_update();
    ros::shutdown();
  }
}

void AnalysisNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const auto& s = buffer_.stats();
  const long rejected = s.rejected_non_finite + s.rejected_backwards + s.rejected_duplicate +
                        s.rejected_out_of_range;
  if (rejected > 0 || windows_discarded_ > 0 || sequence_.missing() > 0) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                 "samples rejected or missing, or windows discarded" +
                     (last_discard_.empty() ? "" : ": " + last_discard_));
  } else if (verdicts_failed_ > 0) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "a comparison was out of tolerance");
  } else {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "analysing");
  }
  stat.add("samples accepted", s.accepted);
  stat.add("samples rejected: non-finite", s.rejected_non_finite);
  stat.add("samples rejected: beyond max_abs_value", s.rejected_out_of_range);
  stat.add("samples rejected: stamp backwards", s.rejected_backwards);
  stat.add("samples rejected: duplicate stamp", s.rejected_duplicate);
  stat.add("samples dropped: older than the buffer", s.dropped_old);
  stat.add("gaps bridged", s.gaps_bridged);
  stat.add("samples missing (sequence gaps)", sequence_.missing());
  stat.add("sequence gaps", sequence_.gaps());
  stat.add("sequence restarts", sequence_.restarts());
  stat.add("passages interrupted", passages_interrupted_);
  stat.add("windows analysed", windows_analysed_);
  stat.add("windows discarded", windows_discarded_);
  stat.add("windows pending", static_cast<int>(pending_.size()));
  stat.add("verdicts out of tolerance", verdicts_failed_);
  stat.add("last verdict", last_verdict_);
  stat.add("last discard reason", last_discard_);
  stat.add("model frequencies", static_cast<int>(model_frequencies_.size()));
}

}  // namespace vbi_ros
