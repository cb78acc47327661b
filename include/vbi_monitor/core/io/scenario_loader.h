// Reads a scenario YAML file into a Scenario, validating every key (docs/scenario_format.md).
#pragma once

#include <string>

#include "vbi_monitor/core/io/config_error.h"
#include "vbi_monitor/core/io/scenario.h"

namespace vbi {

/// Throws ConfigError ("FILE:LINE: key.path: message") on any invalid or unknown key.
Scenario loadScenario(const std::string& path);
/// The same from YAML text; `source` names it in messages.
Scenario parseScenario(const std::string& yaml_text, const std::string& source);

}  // namespace vbi
