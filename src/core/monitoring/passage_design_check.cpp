#include "vbi_monitor/core/monitoring/passage_design_check.h"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "vbi_monitor/core/monitoring/speed_sweep.h"

namespace vbi {

PassageDesignCheck::PassageDesignCheck(const PassageDesignCheckOptions& o) : o_(o) {
  auto bad = [](const std::string& what, double v, const std::string& range) {
    std::ostringstream os;
    os << "PassageDesignCheckOptions." << what << " = " << v << ": accepted " << range;
    throw std::invalid_argument(os.str());
  };
  if (!(o.deck_acceleration_limit > 0.0) || !std::isfinite(o.deck_acceleration_limit)) {
    bad("deck_acceleration_limit", o.deck_acceleration_limit, "> 0 m/s^2, finite");
  }
  if (o.filter_order < 1 || o.filter_order > 16) bad("filter_order", o.filter_order, "1..16");
  if (!(o.pre_buffer >= 0.0) || !std::isfinite(o.pre_buffer)) bad("pre_buffer", o.pre_buffer, ">= 0 s");
  if (!(o.max_duration > 0.0) || !std::isfinite(o.max_duration)) {
    bad("max_duration", o.max_duration, "> 0 s, finite");
  }
}

void PassageDesignCheck::setModelFrequencies(const std::vector<double>& f) { frequencies_ = f; }

double PassageDesignCheck::bandHz() const {
  const double f1 = frequencies_.empty() ? 0.0 : frequencies_[0];
  const double f3 = frequencies_.size() < 3 ? 0.0 : frequencies_[2];
  return designCheckBandHz(f1, f3);
}

void PassageDesignCheck::push(double t, double a, std::vector<PassageDesignCheckResult>& done) {
  if (!std::isfinite(t) || !std::isfinite(a) || (any_sample_ && t <= last_t_)) return;
  any_sample_ = true;
  last_t_ = t;
  recent_.emplace_back(t, a);
  while (!recent_.empty() && recent_.front().first < t - o_.pre_buffer) recent_.pop_front();
  for (auto it = records_.begin(); it != records_.end();) {
    Record& r = it->second;
    if (r.end_known && t > r.end) {  // this sample is past the end: the record is complete
      finish(it->first, r, done);
      it = records_.erase(it);
      continue;
    }
    if (!r.samples.empty() && t - r.samples.front().first > o_.max_duration) {
      r.cut = true;
    } else {
      r.samples.emplace_back(t, a);
    }
    ++it;
  }
}

void PassageDesignCheck::onPassageEvent(PassageEventType type, std::uint32_t id,
                                        const std::string& train_id, double t,
                                        std::vector<PassageDesignCheckResult>& done) {
  if (type == PassageEventType::kEntered) {
    Record r;
    r.train_id = train_id;
    // Samples already here from the entry on (the event may arrive after them).
    for (const auto& s : recent_) {
      if (s.first >= t) r.samples.push_back(s);
    }
    records_[id] = std::move(r);
  } else if (type == PassageEventType::kFreeDecayEnded) {
    auto it = records_.find(id);
    if (it == records_.end()) return;  // its ENTERED was not seen: nothing to judge
    it->second.end = t;
    it->second.end_known = true;
    if (any_sample_ && last_t_ >= t) {
      // The stream is already at the end: what came after it is not the passage's.
      auto& s = it->second.samples;
      while (!s.empty() && s.back().first > t) s.pop_back();
      finish(id, it->second, done);
      records_.erase(it);
    }
  } else if (type == PassageEventType::kInterrupted) {
    records_.erase(id);
  }
}

void PassageDesignCheck::finish(std::uint32_t id, Record& r,
                                std::vector<PassageDesignCheckResult>& done) const {
  const auto& s = r.samples;
  std::vector<double> a;
  a.reserve(s.size());
  for (const auto& p : s) a.push_back(p.second);
  const double dt = s.size() >= 2 ? (s.back().first - s.front().first) / (s.size() - 1.0) : 0.0;
  PassageDesignCheckResult res = judge(a, s.empty() ? 0.0 : s.front().first, dt);
  res.passage_id = id;
  res.train_id = r.train_id;
  if (r.cut) {
    res.note += (res.note.empty() ? "" : "; ") + std::string("record cut at max_duration");
  }
  done.push_back(std::move(res));
}

PassageDesignCheckResult PassageDesignCheck::judge(const std::vector<double>& a_in, double t0,
                                                   double dt) const {
  PassageDesignCheckResult res;
  res.band_hz = bandHz();
  res.limit = o_.deck_acceleration_limit;
  res.samples = static_cast<long>(a_in.size());
  res.start = t0;
  res.end = a_in.empty() ? t0 : t0 + dt * (a_in.size() - 1.0);
  if (a_in.size() < 2 || !(dt > 0.0)) {
    res.note = "fewer than 2 samples: nothing to judge";
    res.passed = false;
    return res;
  }
  Eigen::VectorXd a = Eigen::Map<const Eigen::VectorXd>(a_in.data(), static_cast<Eigen::Index>(a_in.size()));
  a.array() -= a.mean();  // gravity / bias: the deck starts and ends at rest
  res.peak_acceleration = a.cwiseAbs().maxCoeff();
  Eigen::VectorXd band;
  if (res.band_hz < 0.5 / dt) {
    band = bandLimitedAcceleration(a, dt, res.band_hz, o_.filter_order);
  } else {
    band = a;  // the stream holds nothing above its Nyquist frequency: already in the band
    res.note = "band at or above half the sample rate: the raw record is in the band";
  }
  Eigen::Index k = 0;
  res.peak_acceleration_band = band.cwiseAbs().maxCoeff(&k);
  res.time_of_peak = t0 + dt * static_cast<double>(k);
  res.passed = res.peak_acceleration_band <= res.limit;
  return res;
}

}  // namespace vbi
