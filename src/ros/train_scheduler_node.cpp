#include "vbi_monitor/ros/train_scheduler_node.h"

#include "vbi_monitor/TrainPassage.h"
#include "vbi_monitor/core/io/config_error.h"
#include "vbi_monitor/ros/checkpoint_param.h"
#include "vbi_monitor/ros/message_conversion.h"
#include "vbi_monitor/ros/parameters.h"

namespace vbi_ros {

namespace {
// The restart checkpoint, under the node's private namespace.
const char* const kProgressKey = "progress";
}  // namespace

TrainSchedulerNode::TrainSchedulerNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh) {
  using vbi::Range;
  const std::string lib_dir = existingDirectoryParam(pnh_, "train_library", "");
  try {
    library_ = vbi::TrainLibrary::fromDirectory(lib_dir);
  } catch (const vbi::ConfigError& e) {
    throw std::runtime_error(std::string("train library: ") + e.what());
  }
  const std::string timetable = existingFileParam(pnh_, "timetable", "", false);
  // Random traffic is asked for by giving its settings: ~random/trains and the others.
  const bool random = pnh_.hasParam("random");
  if (random) {
    XmlRpc::XmlRpcValue r;
    pnh_.getParam("random", r);
    if (r.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
      throw std::runtime_error("parameter " + paramName(pnh_, "random") +
                               " must be a dictionary (trains, rate_per_hour, speed_min, "
                               "speed_max, min_headway, seed, count)");
    }
  }
  if (timetable.empty() == !random) {
    throw std::runtime_error("give exactly one of " + paramName(pnh_, "timetable") +
                             " (a file) or " + paramName(pnh_, "random") +
                             " (random traffic: at least random/trains)");
  }
  if (!timetable.empty()) {
    try {
      timetable_ = vbi::loadTimetable(timetable, library_);
    } catch (const vbi::ConfigError& e) {
      throw std::runtime_error(std::string("timetable: ") + e.what());
    }
  } else {
    vbi::RandomTrafficOptions o;
    o.rate_per_hour = numberParam(pnh_, "random/rate_per_hour", o.rate_per_hour,
                                  Range{0.01, 3.6e6, true, true}, "1/h");
    o.speed_min = numberParam(pnh_, "random/speed_min", o.speed_min, Range{0, 200, false, true}, "m/s");
    o.speed_max = numberParam(pnh_, "random/speed_max", o.speed_max,
                              Range{o.speed_min, 200, true, true}, "m/s");
    o.min_headway = numberParam(pnh_, "random/min_headway", o.min_headway, Range{0, 86400, true, true}, "s");
    o.seed = static_cast<std::uint64_t>(intParam(pnh_, "random/seed", 1, 0, 2147483647));
    if (!pnh_.getParam("random/trains", o.trains) || o.trains.empty()) {
      throw std::runtime_error("parameter " + paramName(pnh_, "random/trains") +
                               " must be a non-empty list of train names");
    }
    random_count_ = intParam(pnh_, "random/count", 0, 0, 100000000);
    try {
      random_ = std::make_unique<vbi::RandomTraffic>(o, library_);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("parameter ") + paramName(pnh_, "random") + ": " + e.what());
    }
  }
  // Times stay far inside what ros::Time and ros::Duration hold (32-bit seconds).
  lead_time_ = numberParam(pnh_, "lead_time", 5.0, Range{0, vbi::kMaxTimetableTime, false, true}, "s");
  start_delay_ = numberParam(pnh_, "start_delay", 0.0, Range{0, vbi::kMaxTimetableTime, true, true}, "s");
  wait_for_subscribers_ = numberParam(pnh_, "wait_for_subscribers", 10.0, Range{0, 86400, true, true}, "s");
  exit_when_done_ = boolParam(pnh_, "exit_when_done", false);
  next_id_ = static_cast<std::uint32_t>(intParam(pnh_, "first_passage_id", 1, 1, 2147483647));
  resume_ = boolParam(pnh_, "resume", true);
  max_unanswered_ = intParam(pnh_, "max_unanswered", max_unanswered_, 1, 100000);
  answer_timeout_ = numberParam(pnh_, "answer_timeout", answer_timeout_, Range{0.1, 86400, true, true}, "s");
  // The queue holds every passage that may be unanswered at once: none is dropped here.
  // Latched: a late subscriber (a bag record started later, a simulator restarted) still gets
  // the last passage; a restarted simulator refuses the copy of one its lost run had.
  pub_ = nh_.advertise<vbi_monitor::TrainPassage>("passages", static_cast<uint32_t>(max_unanswered_),
                                                  true);
  event_sub_ = nh_.subscribe("passage_events", 10000, &TrainSchedulerNode::onEvent, this);
  updater_.setHardwareID("vbi_train_scheduler");
  updater_.add("schedule", this, &TrainSchedulerNode::diagnose);
}

void TrainSchedulerNode::publish(const vbi::TimetableEntry& e, const ros::Time& entry) {
  const vbi::TrainDefinition* t = library_.find(e.train);
  const vbi_monitor::TrainPassage m = toMessage(e, *t, next_id_++, entry, ros::Time::now());
  // Write ahead: a crash after this line loses the passage rather than publishing it twice.
  // (Synchronous: with the master away the scheduler waits here rather than publish a passage
  // it could not account for after a crash; the simulator and analysis go on meanwhile.)
  pnh_.setParam(kProgressKey, toXmlRpc(vbi::SchedulerProgress{next_id_, handled_ + 1, start_.toSec()}));
  pub_.publish(m);
  unanswered_[m.passage_id] = ros::WallTime::now();
  ++published_;
  ROS_INFO("vbi_train_scheduler: passage %u: '%s' at %.3f m/s, entry at %.3f s", m.passage_id,
           e.train.c_str(), e.speed, entry.toSec());
}

void TrainSchedulerNode::advanceRandom() {
  ++random_published_;
  if (random_count_ > 0 && random_published_ >= random_count_) {
    next_random_.reset();
  } else {
    next_random_ = random_->next();
  }
}

void TrainSchedulerNode::publishOrSkip(const vbi::TimetableEntry& e, const ros::Time& entry,
                                       const ros::Time& now) {
  // Only after a resume can an entry be overdue: it fell due while no scheduler ran.
  if (resumed_ && entry < now) {
    ++skipped_;
    ++handled_;
    pnh_.setParam(kProgressKey, toXmlRpc(vbi::SchedulerProgress{next_id_, handled_, start_.toSec()}));
    ROS_WARN("vbi_train_scheduler: skipped '%s' due at %.3f s: it fell due while the scheduler "
             "was down (now %.3f s)", e.train.c_str(), entry.toSec(), now.toSec());
    return;
  }
  publish(e, entry);
  ++handled_;
}

void TrainSchedulerNode::onEvent(const vbi_monitor::PassageEvent::ConstPtr& m) {
  using E = vbi_monitor::PassageEvent;
  if (m->event != E::SCHEDULED && m->event != E::REFUSED) return;
  if (unanswered_.erase(m->passage_id) == 0) return;  // not ours, or answered already
  if (m->event == E::SCHEDULED) {
    ++accepted_;
  } else {
    ++refused_;
    ROS_WARN("vbi_train_scheduler: passage %u refused by the simulator: %s", m->passage_id,
             m->detail.c_str());
  }
}

void TrainSchedulerNode::expireUnanswered() {
  const ros::WallTime now = ros::WallTime::now();
  for (auto it = unanswered_.begin(); it != unanswered_.end();) {
    if ((now - it->second).toSec() > answer_timeout_) {
      ++unanswered_lost_;
      ROS_WARN_THROTTLE(5.0, "vbi_train_scheduler: passage %u had no answer from the simulator "
                        "within %.1f s: counted as lost on diagnostics", it->first, answer_timeout_);
      it = unanswered_.erase(it);
    } else {
      ++it;
    }
  }
}

void TrainSchedulerNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  if (unanswered_lost_ > 0) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                 std::to_string(unanswered_lost_) + " passage(s) never answered by the simulator");
  } else if (refused_ > 0) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                 std::to_string(refused_) + " passage(s) refused by the simulator");
  } else {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, random_ ? "random traffic" : "timetable");
  }
  stat.add("passages published", published_);
  stat.add("passages accepted by the simulator", accepted_);
  stat.add("passages refused by the simulator", refused_);
  stat.add("passages awaiting an answer", static_cast<int>(unanswered_.size()));
  stat.add("passages lost: no answer within answer_timeout", unanswered_lost_);
  stat.add("publishing paused: too many unanswered", held_);
  stat.add("resumed after a lost run", resumed_ ? "yes" : "no");
  stat.add("passages skipped: due while the scheduler was down", skipped_);
  stat.add("timetable entries left", static_cast<int>(timetable_.size() - next_entry_));
  stat.add("next passage id", next_id_);
}

void TrainSchedulerNode::run() {
  ros::Time::waitForValid();
  // Passages published before the simulator listens would be lost: wait for it (bounded).
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(wait_for_subscribers_);
  while (ros::ok() && pub_.getNumSubscribers() == 0 && ros::WallTime::now() < give_up) {
    ros::WallDuration(0.05).sleep();
  }
  if (pub_.getNumSubscribers() == 0) {
    ROS_WARN("vbi_train_scheduler: nobody subscribes to %s yet; publishing anyway",
             pub_.getTopic().c_str());
  }
  start_ = ros::Time::now() + ros::Duration(start_delay_);
  std::optional<vbi::SchedulerProgress> lost;
  try {
    if (resume_) lost = loadProgress(pnh_, kProgressKey);
  } catch (const MalformedCheckpoint& e) {
    ROS_WARN("vbi_train_scheduler: ignoring a malformed checkpoint: %s", e.what());
  }
  if (random_) next_random_ = random_->next();
  if (lost) {
    // A run of this node was lost: continue its schedule (same origin, same ids onwards) after
    // the entries it already handled, so no passage is published twice.
    resumed_ = true;
    start_.fromSec(lost->start);
    next_id_ = std::max(next_id_, lost->next_passage_id);
    for (long k = 0; k < lost->entries_published; ++k) {
      if (next_entry_ < timetable_.size()) ++next_entry_;
      if (next_random_) advanceRandom();
      ++handled_;
    }
    ROS_WARN("vbi_train_scheduler: resuming after a lost run: %ld entr%s already handled, next "
             "passage id %u", handled_, handled_ == 1 ? "y" : "ies", next_id_);
  }
  const ros::Time start = start_;
  ros::Rate rate(50.0);
  while (ros::ok()) {
    const ros::Time now = ros::Time::now();
    ros::spinOnce();  // answers first, so the unanswered count is current
    expireUnanswered();
    // At most ~max_unanswered passages in flight: the rest wait here, never in a queue that drops.
    auto room = [&]() {
      const bool full = static_cast<int>(unanswered_.size()) >= max_unanswered_;
      if (full && !holding_) ++held_;  // counted once per pause
      holding_ = full;
      return !full;
    };
    while (next_entry_ < timetable_.size() && room()) {
      const ros::Time entry = start + ros::Duration(timetable_[next_entry_].time);
      if ((entry - now).toSec() > lead_time_) break;  // (ros::Time cannot go negative)
      publishOrSkip(timetable_[next_entry_++], entry, now);
    }
    while (next_random_ && room()) {
      const ros::Time entry = start + ros::Duration(next_random_->time);
      if ((entry - now).toSec() > lead_time_) break;
      publishOrSkip(*next_random_, entry, now);
      advanceRandom();
    }
    updater_.update();
    const bool done = next_entry_ >= timetable_.size() && !next_random_;
    // Exit once every passage has its answer (or was counted lost): nothing goes unaccounted.
    if (done && exit_when_done_ && unanswered_.empty()) break;
    rate.sleep();  // (answers are taken at the top of the loop)
  }
  updater_.force_update();
  pnh_.deleteParam(kProgressKey);  // a clean stop: nothing to resume
}

}  // namespace vbi_ros
