#include "vbi_monitor/core/vbi/sensor.h"

#include <sstream>
#include <stdexcept>

namespace vbi {

SensorPoint::SensorPoint(std::string name, const StructuralModel& model, const LinePoint& at)
    : name_(std::move(name)), at_(at) {
  if (!model.contains(at)) {
    std::ostringstream os;
    os << "sensor '" << name_ << "' at x = " << at.x << " m is off the structure";
    throw std::invalid_argument(os.str());
  }
  row_ = model.interpolate(at);
}

SensorPoint::SensorPoint(std::string name, const SolidBridgeModel& model, int node, Axis axis)
    : name_(std::move(name)), node_(node), axis_(axis) {
  if (node < 0 || node >= model.mesh().numNodes() || model.solidDof(node, axis) < 0) {
    std::ostringstream os;
    os << "sensor '" << name_ << "': node " << node << " is not a free node of the 3D model";
    throw std::invalid_argument(os.str());
  }
  at_ = {-1, model.mesh().nodes[node].x()};
  row_ = model.nodeRow(node, axis);
}

}  // namespace vbi
