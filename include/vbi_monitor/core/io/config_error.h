// The error every configuration reader of the core throws, and the accepted range of a number
// (also used to check ROS parameters). Free of yaml-cpp so that any layer can include it.
#pragma once

#include <limits>
#include <stdexcept>
#include <string>

namespace vbi {

/// A configuration error: what() is "FILE:LINE: KEY.PATH: message" (with the value and what is
/// accepted).
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Accepted range of a number.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;
  bool allow_infinite = false;

  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range any() { return {}; }
  static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
  /// "[lo, hi]", "> 0", "any finite number", ...
  std::string describe() const;
  /// False for NaN, and for +-inf unless allow_infinite.
  bool contains(double v) const;
};

/// A number as configuration messages quote it: 12 significant digits (200.0001, 1e+300).
std::string formatNumber(double v);

}  // namespace vbi
