#include "vbi_monitor/core/io/config_error.h"

#include <cmath>
#include <sstream>

namespace vbi {

std::string formatNumber(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

namespace {
std::string fmt(double v) { return formatNumber(v); }
}  // namespace

std::string Range::describe() const {
  std::ostringstream os;
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi) {
    os << (min_inclusive ? "[" : "(") << fmt(min) << ", " << fmt(max)
       << (max_inclusive ? "]" : ")");
  } else if (lo) {
    os << (min_inclusive ? ">= " : "> ") << fmt(min);
  } else if (hi) {
    os << (max_inclusive ? "<= " : "< ") << fmt(max);
  } else {
    os << "any finite number";
  }
  return os.str();
}

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (std::isinf(v) && !allow_infinite) return false;
  if (min_inclusive ? v < min : v <= min) return false;
  if (max_inclusive ? v > max : v >= max) return false;
  return true;
}

}  // namespace vbi
