// vbi_train_scheduler: publishes train passages from a timetable or random traffic.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vbi_monitor/PassageEvent.h"
#include "vbi_monitor/core/io/train_library.h"

namespace vbi_ros {

class TrainSchedulerNode {
 public:
  /// Reads parameters, library and timetable; throws std::runtime_error naming the parameter,
  /// file, entry and field on bad input.
  TrainSchedulerNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  void run();

 private:
  void publish(const vbi::TimetableEntry& e, const ros::Time& entry);
  void publishOrSkip(const vbi::TimetableEntry& e, const ros::Time& entry, const ros::Time& now);
  void advanceRandom();
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);
  /// The simulator's answer (SCHEDULED or REFUSED) to a passage this node published.
  void onEvent(const vbi_monitor::PassageEvent::ConstPtr& m);
  /// Passages unanswered for longer than ~answer_timeout are counted as lost.
  void expireUnanswered();

  ros::NodeHandle nh_, pnh_;
  vbi::TrainLibrary library_;
  std::vector<vbi::TimetableEntry> timetable_;
  std::unique_ptr<vbi::RandomTraffic> random_;
  std::optional<vbi::TimetableEntry> next_random_;
  int random_count_ = 0;   ///< 0: unlimited
  int random_published_ = 0;
  double lead_time_ = 5.0;
  double start_delay_ = 0.0;
  double wait_for_subscribers_ = 10.0;
  bool exit_when_done_ = false;
  std::uint32_t next_id_ = 1;
  ros::Publisher pub_;
  diagnostic_updater::Updater updater_;
  long published_ = 0;
  size_t next_entry_ = 0;
  bool resume_ = true;    ///< ~resume: continue a lost run from ~progress
  bool resumed_ = false;
  long handled_ = 0;      ///< entries published or skipped, counted from the first run
  long skipped_ = 0;
  ros::Time start_;       ///< the schedule's time origin
  // Every passage published is accounted for: answered (accepted or refused) or counted lost.
  ros::Subscriber event_sub_;
  std::map<std::uint32_t, ros::WallTime> unanswered_;  ///< published, no answer yet
  int max_unanswered_ = 500;   ///< publishing waits while this many are unanswered
  double answer_timeout_ = 30.0;  ///< s (wall)
  long accepted_ = 0, refused_ = 0, unanswered_lost_ = 0;
  long held_ = 0;           ///< times publishing paused at ~max_unanswered
  bool holding_ = false;
};

}  // namespace vbi_ros
