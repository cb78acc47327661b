// The one place where core types and ROS messages meet.
#pragma once

#include <ros/time.h>

#include <string>
#include <vector>

#include "vbi_monitor/PassageEvent.h"
#include "vbi_monitor/TrainPassage.h"
#include "vbi_monitor/VehicleDescription.h"
#include "vbi_monitor/core/monitoring/passage_manager.h"
#include "vbi_monitor/core/io/scenario.h"

namespace vbi_ros {

vbi_monitor::VehicleDescription toMessage(const vbi::VehicleSpec& v);
/// Throws std::invalid_argument naming the field if the type is unknown.
vbi::VehicleSpec fromMessage(const vbi_monitor::VehicleDescription& m);

/// A passage request in simulated seconds: t_sim = (entry_time - time_origin).
vbi::PassageRequest fromMessage(const vbi_monitor::TrainPassage& m, const ros::Time& time_origin);

uint8_t toMessage(vbi::PassageEventType t);
const char* eventName(uint8_t event);

}  // namespace vbi_ros
