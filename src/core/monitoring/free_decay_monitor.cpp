#include "vbi_monitor/core/monitoring/free_decay_monitor.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "vbi_monitor/core/io/config_error.h"
#include "vbi_monitor/core/signal/butterworth.h"

namespace vbi {

namespace {

void check(const std::string& key, double v, const Range& range, const std::string& unit = "") {
  if (!range.contains(v)) {
    std::ostringstream os;
    os << "FreeDecayMonitorOptions." << key << " = " << v << " is out of range: accepted "
       << range.describe() << (unit.empty() ? "" : " " + unit);
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

FreeDecayMonitor::FreeDecayMonitor(const FreeDecayMonitorOptions& o) : o_(o) {
  validate(o_);
  buffer_ = SampleBuffer(o_.buffer, o_.max_abs_value, o_.max_stamp_jump);
  FreeDecayDetectorOptions d;
  d.trigger_rms = o_.detector_trigger;
  detector_ = FreeDecayDetector(d);
}

void FreeDecayMonitor::reconfigure(const FreeDecayMonitorOptions& o) {
  validate(o);
  // What the buffer and the detector were built with stays: changing it would mean a new stream.
  auto fixed = [&](const char* name, bool same) {
    if (!same) {
      throw std::invalid_argument(std::string("FreeDecayMonitorOptions.") + name +
                                  " cannot change while running (restart the analysis)");
    }
  };
  fixed("sensor", o.sensor == o_.sensor);
  fixed("quantity", o.quantity == o_.quantity);
  fixed("buffer", o.buffer == o_.buffer);
  fixed("max_abs_value", o.max_abs_value == o_.max_abs_value);
  fixed("max_stamp_jump", o.max_stamp_jump == o_.max_stamp_jump);
  fixed("detector_trigger", o.detector_trigger == o_.detector_trigger);
  o_ = o;  // windows already opened keep their bounds; filters and verdicts use the new values
}

void FreeDecayMonitor::validate(const FreeDecayMonitorOptions& o) {
  if (o.quantity != "velocity" && o.quantity != "acceleration") {
    throw std::invalid_argument("FreeDecayMonitorOptions.quantity = '" + o.quantity +
                                "': accepted velocity or acceleration");
  }
  check("window", o.window, Range{0.5, 3600, true, true}, "s");
  check("decay_delay", o.decay_delay, Range::nonNegative(), "s");
  check("highpass_hz", o.highpass_hz, Range::positive(), "Hz");
  check("lowpass_hz", o.lowpass_hz, Range{o.highpass_hz, INFINITY, false, true}, "Hz");
  check("filter_order", o.filter_order, Range::closed(1, 16));
  check("tolerance", o.tolerance, Range{0, 1, false, true});
  check("max_peaks", o.max_peaks, Range::closed(1, 50));
  check("min_frequency", o.min_frequency, Range::nonNegative(), "Hz");
  check("max_frequency", o.max_frequency, Range::nonNegative(), "Hz");
  check("max_gap", o.max_gap, Range::positive(), "s");
  check("buffer", o.buffer, Range{o.window + o.decay_delay, 1e6, false, true}, "s");
  check("detector_trigger", o.detector_trigger, Range::positive());
  check("max_abs_value", o.max_abs_value, Range::positive(), "signal units");
  check("max_window_samples", static_cast<double>(o.max_window_samples),
        Range::closed(16, 2147483648.0));
  check("max_sample_rate", o.max_sample_rate, Range{0, 1e6, false, true}, "Hz");
  check("max_stamp_jump", o.max_stamp_jump, Range::positive(), "s");
  check("max_event_skew", o.max_event_skew, Range::positive(), "s");
  check("unknown_passage_grace", o.unknown_passage_grace, Range::nonNegative(), "s");
  check("max_occupancy", o.max_occupancy, Range::positive(), "s");
}

SampleBuffer::PushResult FreeDecayMonitor::push(double t, double value,
                                                std::vector<FreeDecayWindowResult>& results) {
  const auto r = buffer_.push(t, value);
  if (r != SampleBuffer::PushResult::kAccepted) return r;
  if (!std::isfinite(first_sample_) || buffer_.stats().stream_resets > resets_seen_) {
    first_sample_ = buffer_.earliest();
    resets_seen_ = buffer_.stats().stream_resets;
  }
  if (o_.detect_free_decay && !events_seen_) {
    if (auto start = detector_.push(t, value)) {
      pending_.push_back({0, *start + o_.decay_delay, *start + o_.decay_delay + o_.window});
      ++stats_.free_decays_detected;
      stats_.last_free_decay_start = *start;
    }
  }
  while (!pending_.empty() && pending_.front().end <= t) {
    const Window w = pending_.front();
    pending_.pop_front();
    if (w.passage_id == 0 && detector_.lastForcedStart() > w.start &&
        detector_.lastForcedStart() < w.end) {
      results.push_back(discard(w, "a new forced vibration began inside the window"));
      continue;
    }
    if (const std::string busy = occupiedDuring(w); !busy.empty()) {
      results.push_back(discard(w, busy));
      continue;
    }
    results.push_back(analyse(w));
  }
  return r;
}

void FreeDecayMonitor::onPassageEvent(PassageEventType type, std::uint32_t passage_id, double t,
                                      const std::string& detail,
                                      std::vector<FreeDecayWindowResult>& results) {
  events_seen_ = true;
  if (const std::string why = implausible(type, passage_id, t); !why.empty()) {
    ++stats_.events_ignored;
    stats_.last_ignored_event = why;
    return;
  }
  // Bounded memory: ids increase, so the oldest are the ones to forget.
  auto remember = [](auto& c) { while (c.size() > 10000) c.erase(c.begin()); };
  if (type == PassageEventType::kScheduled || type == PassageEventType::kEntered) {
    known_.insert(passage_id);
    remember(known_);
  }
  if (type == PassageEventType::kEntered) {
    occupancy_[passage_id] = {t, INFINITY};
    remember(occupancy_);
  } else if (type == PassageEventType::kLeft || type == PassageEventType::kInterrupted) {
    if (auto it = occupancy_.find(passage_id); it != occupancy_.end()) {
      it->second.left = type == PassageEventType::kLeft ? t : std::min(it->second.left, t);
    }
  }
  if (type == PassageEventType::kLeft) {
    pending_.push_back({passage_id, t + o_.decay_delay, t + o_.decay_delay + o_.window});
  } else if (type == PassageEventType::kInterrupted) {
    ++stats_.passages_interrupted;
    bool had_window = false;
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (it->passage_id == passage_id) {
        had_window = true;
        results.push_back(discard(*it, "passage interrupted: " + detail));
        it = pending_.erase(it);
      } else {
        ++it;
      }
    }
    // Interrupted before its free decay began (or its window was lost with a restart of the
    // analysis): it still gets a result, so no passage goes without one.
    if (!had_window && !resolved_.count(passage_id)) {
      results.push_back(
          discard({passage_id, t, t}, "passage interrupted before its free-decay window: " + detail));
    }
  } else if (type == PassageEventType::kEntered) {
    // A train on the bridge during a window means it is no free decay.
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (t < it->end) {
        results.push_back(discard(*it, "passage " + std::to_string(passage_id) + " entered at " +
                                           std::to_string(t) + " s, inside the window"));
        it = pending_.erase(it);
      } else {
        ++it;
      }
    }
  }
}

FreeDecayWindowResult FreeDecayMonitor::analyseNow(double window) {
  const double length = window > 0.0 ? window : o_.window;
  const double end = buffer_.empty() ? 0.0 : buffer_.latest();
  const Window w{0, end - length, end};
  if (!Range{0.5, 3600, true, true}.contains(length)) {
    std::ostringstream why;
    why << "window " << length << " s is out of range: accepted [0.5, 3600] s";
    return discard(w, why.str());
  }
  if (buffer_.empty()) return discard(w, "no sample received yet");
  if (const std::string busy = occupiedDuring(w); !busy.empty()) return discard(w, busy);
  return analyse(w);
}

void FreeDecayMonitor::setModel(std::vector<double> frequencies_hz,
                                std::vector<std::string> descriptions,
                                std::vector<double> sensor_amplitudes) {
  model_frequencies_ = std::move(frequencies_hz);
  model_descriptions_ = std::move(descriptions);
  model_amplitudes_ = std::move(sensor_amplitudes);
}

std::string FreeDecayMonitor::implausible(PassageEventType type, std::uint32_t id, double t) const {
  if (type != PassageEventType::kEntered && type != PassageEventType::kLeft) return "";
  std::ostringstream why;
  const char* what = type == PassageEventType::kEntered ? "ENTERED" : "LEFT";
  if (!std::isfinite(t)) {
    why << what << " of passage " << id << " with a non-finite stamp";
  } else if (!buffer_.empty() && std::abs(t - buffer_.latest()) > o_.max_event_skew) {
    why << what << " of passage " << id << " stamped " << t << " s, more than " << o_.max_event_skew
        << " s from the stream (latest sample " << buffer_.latest() << " s)";
  } else if (type == PassageEventType::kLeft && !known_.count(id) && std::isfinite(first_sample_) &&
             t - first_sample_ > o_.unknown_passage_grace) {
    why << "LEFT of passage " << id << ", which was never scheduled or entered here";
  }
  return why.str();
}

std::string FreeDecayMonitor::occupiedDuring(const Window& w) const {
  for (const auto& [id, o] : occupancy_) {
    if (id == w.passage_id) continue;
    const double left = std::min(o.left, o.entered + o_.max_occupancy);
    if (o.entered < w.end && left > w.start) {
      std::ostringstream why;
      why << "passage " << id << " was on the bridge during the window (entered " << o.entered
          << " s, " << (std::isfinite(o.left) ? "left " + std::to_string(o.left) + " s" : "not left")
          << ")";
      return why.str();
    }
  }
  return "";
}

FreeDecayMonitorStats FreeDecayMonitor::stats() const {
  FreeDecayMonitorStats s = stats_;
  s.passages_on_bridge = 0;
  const double now = buffer_.empty() ? 0.0 : buffer_.latest();
  for (const auto& [id, o] : occupancy_) {
    s.passages_on_bridge += !std::isfinite(o.left) && now - o.entered < o_.max_occupancy;
  }
  s.samples = buffer_.stats();
  s.windows_pending = static_cast<int>(pending_.size());
  s.model_frequencies = static_cast<int>(model_frequencies_.size());
  return s;
}

void FreeDecayMonitor::resolved(std::uint32_t passage_id) {
  if (passage_id == 0) return;
  resolved_.insert(passage_id);
  while (resolved_.size() > 1000) resolved_.erase(resolved_.begin());  // ids increase
}

FreeDecayWindowResult FreeDecayMonitor::discard(const Window& w, const std::string& reason) {
  ++stats_.windows_discarded;
  stats_.last_discard_reason = reason;
  FreeDecayWindowResult r;
  r.passage_id = w.passage_id;
  r.start = w.start;
  r.end = w.end;
  r.discarded = true;
  r.discard_reason = reason;
  r.within_tolerance = false;
  r.verdict = "DISCARDED: " + reason;
  resolved(w.passage_id);
  return r;
}

FreeDecayWindowResult FreeDecayMonitor::analyse(const Window& w) {
  const double interval = buffer_.medianInterval();
  if (!(interval > 0.0)) return discard(w, "no sample interval");
  const double fs = 1.0 / interval;
  if (!(fs <= o_.max_sample_rate)) {
    std::ostringstream why;
    why << "median sample interval " << interval << " s means " << fs
        << " Hz, above max_sample_rate " << o_.max_sample_rate << " Hz (implausible stamps)";
    return discard(w, why.str());
  }
  // The count SampleBuffer::extract would resample to, in double: no overflow before the check.
  const double points = std::floor((w.end - w.start) * fs + 1e-9) + 1.0;
  if (!(points <= static_cast<double>(o_.max_window_samples))) {
    std::ostringstream why;
    why << "window of " << points << " samples at " << fs << " Hz exceeds max_window_samples "
        << o_.max_window_samples;
    return discard(w, why.str());
  }
  Eigen::VectorXd x;
  try {
    x = buffer_.extract(w.start, w.end, fs, o_.max_gap);
  } catch (const std::invalid_argument& e) {
    return discard(w, e.what());
  }
  if (o_.lowpass_hz >= 0.5 * fs || o_.highpass_hz >= 0.5 * fs) {
    return discard(w, "filter cut-offs must be below the Nyquist frequency " +
                          std::to_string(0.5 * fs) + " Hz");
  }
  FreeDecayWindowResult r;
  try {
    const auto hs = designButterworth(o_.filter_order, o_.highpass_hz, fs, FilterType::kHighPass);
    const auto ls = designButterworth(o_.filter_order, o_.lowpass_hz, fs, FilterType::kLowPass);
    r.highpass.samples = zeroPhaseFilter(hs, x);
    r.lowpass.samples = zeroPhaseFilter(ls, x);
    r.bandpass.samples = zeroPhaseFilter(ls, r.highpass.samples);
  } catch (const std::invalid_argument& e) {
    return discard(w, e.what());
  }
  ModalIdentificationOptions o;
  o.peaks.min_hz = std::max(o_.min_frequency, o_.highpass_hz);
  o.peaks.max_hz = o_.max_frequency > 0.0 ? o_.max_frequency : o_.lowpass_hz;
  o.peaks.max_peaks = o_.max_peaks;
  o.peaks.min_separation_hz = 2.0 / (w.end - w.start);
  AmplitudeSpectrum spec;
  std::vector<IdentifiedMode> modes;
  try {
    spec = amplitudeSpectrum(r.bandpass.samples, fs, o.spectrum);
    modes = identifyModes(spec, r.bandpass.samples, fs, o);
  } catch (const std::invalid_argument& e) {
    return discard(w, e.what());  // e.g. non-finite after filtering huge values
  }
  r.matches = matchModes(modes, model_frequencies_, o_.tolerance, model_amplitudes_);
  r.passage_id = w.passage_id;
  r.start = w.start;
  r.end = w.end;
  r.sample_rate_hz = fs;

  std::ostringstream hpdesc, lpdesc, bpdesc;
  hpdesc << o_.quantity << ", high-pass " << o_.highpass_hz << " Hz (Butterworth order "
         << o_.filter_order << ", zero phase)";
  lpdesc << o_.quantity << ", low-pass " << o_.lowpass_hz << " Hz (Butterworth order "
         << o_.filter_order << ", zero phase)";
  bpdesc << o_.quantity << ", band-pass " << o_.highpass_hz << " to " << o_.lowpass_hz
         << " Hz (Butterworth order " << o_.filter_order << ", zero phase)";
  r.highpass.description = hpdesc.str();
  r.lowpass.description = lpdesc.str();
  r.bandpass.description = bpdesc.str();
  r.spectrum.bin_hz = spec.bin_hz;
  for (size_t k = 0; k < spec.frequency_hz.size() && spec.frequency_hz[k] <= o.peaks.max_hz * 1.5; ++k) {
    r.spectrum.frequency_hz.push_back(spec.frequency_hz[k]);
    r.spectrum.amplitude.push_back(spec.amplitude[k]);
  }

  std::ostringstream v;
  if (r.matches.empty()) {
    r.within_tolerance = false;
    v << "no spectral peak in [" << o.peaks.min_hz << ", " << o.peaks.max_hz << "] Hz";
  } else if (model_frequencies_.empty()) {
    r.within_tolerance = false;
    v << "identified " << r.matches[0].identified.frequency_hz
      << " Hz; no model frequencies received (modal_frequencies)";
  } else {
    const auto& m = r.matches[0];
    r.within_tolerance = m.within_tolerance;
    v << (m.within_tolerance ? "PASS" : "FAIL") << ": identified " << m.identified.frequency_hz
      << " Hz vs model mode " << m.model_index + 1 << " " << m.model_frequency_hz << " Hz";
    if (m.model_index < static_cast<int>(model_descriptions_.size())) {
      v << " (" << model_descriptions_[m.model_index] << ")";
    }
    v << ", error " << 100.0 * m.relative_error << " % (tolerance " << 100.0 * o_.tolerance
      << " %)";
    if (std::isfinite(m.identified.damping_ratio)) {
      v << ", damping " << 100.0 * m.identified.damping_ratio << " %";
    }
  }
  r.verdict = v.str();
  stats_.last_verdict = r.verdict;
  if (!r.within_tolerance) ++stats_.verdicts_failed;
  resolved(w.passage_id);
  ++stats_.windows_analysed;
  return r;
}

}  // namespace vbi
