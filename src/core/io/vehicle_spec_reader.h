// Reading vehicle entries (a scenario's train.vehicles, a train definition's vehicles) from YAML.
// A private header of core/io, next to yaml_reader.h whose YamlMap it takes.
#pragma once

#include <string>
#include <vector>

#include "vbi_monitor/core/vbi/vehicle_spec.h"
#include "yaml_reader.h"

namespace vbi {

/// One vehicle entry; throws ConfigError naming the key (docs/scenario_format.md, "Vehicles").
VehicleSpec parseVehicleSpec(const YamlMap& m);
/// A list of vehicle entries under `key`, each repeated as its `repeat` key says.
std::vector<VehicleSpec> parseVehicleList(const YamlMap& m, const std::string& key);

}  // namespace vbi
