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

}  // namespace vbi
