#include "vbi_monitor/ros/checkpoint_param.h"

#include <cmath>
#include <stdexcept>

namespace vbi_ros {

namespace {
using XmlRpc::XmlRpcValue;

double number(XmlRpcValue& s, const std::string& field) {
  if (!s.hasMember(field)) throw std::runtime_error("missing field '" + field + "'");
  XmlRpcValue& v = s[field];
  if (v.getType() == XmlRpcValue::TypeDouble) return static_cast<double>(v);
  if (v.getType() == XmlRpcValue::TypeInt) return static_cast<int>(v);
  throw std::runtime_error("field '" + field + "' must be a number");
}

XmlRpcValue& list(XmlRpcValue& s, const std::string& field) {
  if (!s.hasMember(field) || s[field].getType() != XmlRpcValue::TypeArray) {
    throw std::runtime_error("field '" + field + "' must be a list");
  }
  return s[field];
}

// XML-RPC has 32-bit ints: ids travel as doubles (exact up to 2^53).
XmlRpcValue toValue(double x) { return XmlRpcValue(x); }
}  // namespace

XmlRpcValue toXmlRpc(const vbi::SimulatorCheckpoint& c) {
  XmlRpcValue s;
  s["origin"] = c.origin;
  s["last_stamp"] = c.last_stamp;
  s["wall_time"] = c.wall_time;
  s["pace"] = c.pace;
  s["event_subscribers"] = c.event_subscribers;
  s["sample_subscribers"] = c.sample_subscribers;
  XmlRpcValue ids, trains;
  ids.setSize(static_cast<int>(c.open_passages.size()));
  trains.setSize(static_cast<int>(c.open_passages.size()));
  for (size_t i = 0; i < c.open_passages.size(); ++i) {
    ids[static_cast<int>(i)] = toValue(c.open_passages[i].id);
    trains[static_cast<int>(i)] = c.open_passages[i].train_id;
  }
  s["open_passage_ids"] = ids;
  s["open_passage_trains"] = trains;
  return s;
}

XmlRpcValue toXmlRpc(const vbi::SchedulerProgress& p) {
  XmlRpcValue s;
  s["next_passage_id"] = toValue(p.next_passage_id);
  s["entries_published"] = toValue(static_cast<double>(p.entries_published));
  s["start"] = p.start;
  return s;
}

namespace {
// Reads the dictionary under `key` with `parse`; throws MalformedCheckpoint naming the parameter.
template <class T, class Parse>
std::optional<T> parseStruct(const ros::NodeHandle& pnh, const std::string& key, Parse parse) {
  XmlRpcValue s;
  if (!pnh.hasParam(key) || !pnh.getParam(key, s)) return std::nullopt;
  try {
    if (s.getType() != XmlRpcValue::TypeStruct) throw std::runtime_error("not a dictionary");
    return parse(s);
  } catch (const std::exception& e) {
    throw MalformedCheckpoint("parameter " + pnh.resolveName(key) + ": " + e.what());
  }
}

}  // namespace

std::optional<vbi::SimulatorCheckpoint> loadCheckpoint(const ros::NodeHandle& pnh,
                                                       const std::string& key) {
  return parseStruct<vbi::SimulatorCheckpoint>(pnh, key, [](XmlRpcValue& s) {
    vbi::SimulatorCheckpoint c;
    c.origin = number(s, "origin");
    c.last_stamp = number(s, "last_stamp");
    c.wall_time = number(s, "wall_time");
    c.pace = number(s, "pace");
    c.event_subscribers = static_cast<int>(number(s, "event_subscribers"));
    c.sample_subscribers = static_cast<int>(number(s, "sample_subscribers"));
    XmlRpcValue& ids = list(s, "open_passage_ids");
    XmlRpcValue& trains = list(s, "open_passage_trains");
    if (ids.size() != trains.size()) throw std::runtime_error("open passage lists differ in length");
    for (int i = 0; i < ids.size(); ++i) {
      const double id = ids[i].getType() == XmlRpcValue::TypeDouble ? static_cast<double>(ids[i])
                                                                     : -1.0;
      if (!(id >= 0.0 && id <= 4294967295.0) || trains[i].getType() != XmlRpcValue::TypeString) {
        throw std::runtime_error("open passage " + std::to_string(i) + " is malformed");
      }
      c.open_passages.push_back({static_cast<std::uint32_t>(id), static_cast<std::string>(trains[i])});
    }
    if (!std::isfinite(c.origin) || !std::isfinite(c.last_stamp) || !std::isfinite(c.wall_time) ||
        !(c.last_stamp >= c.origin)) {
      throw std::runtime_error("times are not finite or out of order");
    }
    return c;
  });
}

std::optional<vbi::SchedulerProgress> loadProgress(const ros::NodeHandle& pnh,
                                                   const std::string& key) {
  return parseStruct<vbi::SchedulerProgress>(pnh, key, [](XmlRpcValue& s) {
    vbi::SchedulerProgress p;
    const double id = number(s, "next_passage_id");
    const double n = number(s, "entries_published");
    p.start = number(s, "start");
    if (!(id >= 1.0 && id <= 4294967295.0)) throw std::runtime_error("next_passage_id out of range");
    if (!(n >= 0.0 && n < 9.0e15)) throw std::runtime_error("entries_published out of range");
    if (!(std::isfinite(p.start) && p.start >= 0.0)) throw std::runtime_error("start must be >= 0");
    p.next_passage_id = static_cast<std::uint32_t>(id);
    p.entries_published = static_cast<long>(n);
    return p;
  });
}

}  // namespace vbi_ros
