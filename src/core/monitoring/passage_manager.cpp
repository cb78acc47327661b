#include "vbi_monitor/core/monitoring/passage_manager.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace vbi {

PassageManager::PassageManager(VbiSimulation& sim, const PassageManagerOptions& o)
    : sim_(sim), o_(o) {
  const auto& line = sim_.model().lines()[sim_.railLine()];
  rail_end_ = line.xEnd();
  if (!(o_.bridge_end > o_.bridge_start)) {
    throw std::invalid_argument("passage manager: bridge_end must exceed bridge_start");
  }
  if (!(o_.approach_distance > 0.0) || !(o_.free_decay >= 0.0)) {
    throw std::invalid_argument("passage manager: approach_distance > 0 and free_decay >= 0");
  }
}

double PassageManager::insertTime(const PassageRequest& r) const {
  return r.entry_time - o_.approach_distance / r.speed;
}

PassageEventRecord PassageManager::submit(const PassageRequest& r) {
  PassageEventRecord ev{r.id, r.train_id, PassageEventType::kRefused, sim_.time(), ""};
  std::ostringstream why;
  if (seen_ids_.count(r.id)) {
    why << "passage id " << r.id << " was already received";
  } else if (!(r.speed > 0.0) || !(r.speed <= 200.0) || !std::isfinite(r.speed)) {
    why << "speed " << r.speed << " m/s out of range: accepted (0, 200]";
  } else if (!std::isfinite(r.entry_time)) {
    why << "entry time is not finite";
  } else if (r.vehicles.empty()) {
    why << "the train has no vehicles";
  } else {
    for (size_t i = 0; i < r.vehicles.size() && why.str().empty(); ++i) {
      try {
        buildVehicle(r.vehicles[i]);
      } catch (const std::exception& e) {
        why << "vehicle " << i << " (" << vehicleTypeName(r.vehicles[i].type) << "): " << e.what();
      }
    }
    const double late = sim_.time() - insertTime(r);
    if (why.str().empty() && sim_.time() > r.entry_time) {
      why << std::fixed << std::setprecision(3) << "arrived " << late
          << " s too late: its entry time " << r.entry_time + report_offset_
          << " s has passed (now " << sim_.time() + report_offset_ << " s)";
    }
  }
  if (!why.str().empty()) {
    ev.detail = why.str();
    return ev;
  }
  seen_ids_.insert(r.id);
  pending_.push_back(r);
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const PassageRequest& a, const PassageRequest& b) {
                     return a.entry_time < b.entry_time;
                   });
  ev.type = PassageEventType::kScheduled;
  std::ostringstream d;
  d << r.vehicles.size() << " vehicle(s) at " << r.speed << " m/s, entry at " << std::fixed
    << std::setprecision(3) << r.entry_time + report_offset_ << " s";
  ev.detail = d.str();
  return ev;
}

void PassageManager::track(const PassageRequest& r, const std::vector<int>& vehicle_ids) {
  Active a;
  a.request = r;
  a.vehicle_ids = vehicle_ids;
  TrainSpec spec;
  spec.vehicles = r.vehicles;
  spec.speed = r.speed;
  a.offsets = spec.vehicleOffsets();
  a.length = spec.length();
  seen_ids_.insert(r.id);
  active_.push_back(std::move(a));
}

void PassageManager::interruptAll(const std::string& reason,
                                  std::vector<PassageEventRecord>& events) {
  const double t = sim_.time();
  for (const auto& p : pending_) {
    events.push_back({p.id, p.train_id, PassageEventType::kInterrupted, t, reason});
  }
  for (const auto& a : active_) {
    for (int id : a.vehicle_ids) sim_.removeVehicle(id);
    events.push_back({a.request.id, a.request.train_id, PassageEventType::kInterrupted, t, reason});
  }
  pending_.clear();
  active_.clear();
}

std::vector<OpenPassage> PassageManager::openPassages() const {
  std::vector<OpenPassage> out;
  for (const auto& a : active_) out.push_back({a.request.id, a.request.train_id});
  for (const auto& p : pending_) out.push_back({p.id, p.train_id});
  return out;
}

double PassageManager::frontPosition(const Active& a, double t) const {
  return o_.bridge_start - a.request.speed * (a.request.entry_time - t);
}

void PassageManager::beforeStep(std::vector<PassageEventRecord>&) {
  const double t = sim_.time();
  while (!pending_.empty() && insertTime(pending_.front()) <= t + 1e-12) {
    Active a;
    a.request = pending_.front();
    pending_.erase(pending_.begin());
    TrainSpec spec;
    spec.vehicles = a.request.vehicles;
    spec.speed = a.request.speed;
    a.offsets = spec.vehicleOffsets();
    a.length = spec.length();
    const double x0 = frontPosition(a, t);
    for (size_t i = 0; i < spec.vehicles.size(); ++i) {
      a.vehicle_ids.push_back(
          sim_.addVehicle(buildVehicle(spec.vehicles[i]), x0 - a.offsets[i], spec.speed));
    }
    // On a flexible approach track, start from static equilibrium (superposed on the motion).
    sim_.placeInStaticEquilibrium(a.vehicle_ids);
    active_.push_back(std::move(a));
  }
}

void PassageManager::afterStep(std::vector<PassageEventRecord>& events) {
  const double t = sim_.time();
  for (auto& a : active_) {
    const double front = frontPosition(a, t);
    const double rear = front - a.length;
    if (!a.entered && front >= o_.bridge_start) {
      a.entered = true;
      events.push_back({a.request.id, a.request.train_id, PassageEventType::kEntered, t, ""});
    }
    if (!a.left && rear > o_.bridge_end) {
      a.left = true;
      a.left_time = t;
      events.push_back({a.request.id, a.request.train_id, PassageEventType::kLeft, t, ""});
    }
    if (!a.removed && rear > rail_end_) {
      for (int id : a.vehicle_ids) sim_.removeVehicle(id);
      a.removed = true;
    }
  }
  for (auto it = active_.begin(); it != active_.end();) {
    if (it->left && it->removed && t >= it->left_time + o_.free_decay - 1e-12) {
      events.push_back({it->request.id, it->request.train_id, PassageEventType::kFreeDecayEnded,
                        t, ""});
      it = active_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace vbi
