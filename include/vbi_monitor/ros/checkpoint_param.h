// Restart checkpoints kept on the parameter server: it outlives a node that crashes, so the
// node respawned by roslaunch finds what the lost process left (a fresh master starts clean).
#pragma once

#include <ros/ros.h>

#include <optional>
#include <string>

#include "vbi_monitor/core/monitoring/restart_checkpoint.h"

namespace vbi_ros {

void storeCheckpoint(const ros::NodeHandle& pnh, const std::string& key,
                     const vbi::SimulatorCheckpoint& c);
void storeProgress(const ros::NodeHandle& pnh, const std::string& key,
                   const vbi::SchedulerProgress& p);

/// The checkpoint under `key`, if there is one. A malformed one is reported in `problem` (naming
/// the parameter and field) and ignored: the node then starts afresh rather than not at all.
std::optional<vbi::SimulatorCheckpoint> loadCheckpoint(const ros::NodeHandle& pnh,
                                                       const std::string& key,
                                                       std::string& problem);
std::optional<vbi::SchedulerProgress> loadProgress(const ros::NodeHandle& pnh,
                                                   const std::string& key, std::string& problem);

}  // namespace vbi_ros
