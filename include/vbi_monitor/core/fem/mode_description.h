// Plain-words description of mode shapes: which line moves most and how many half-waves.
#pragma once

#include <string>
#include <vector>

#include "vbi_monitor/core/fem/eigen_analysis.h"
#include "vbi_monitor/core/fem/structural_model.h"

namespace vbi {

struct ModeDescription {
  std::string line;       ///< the line with the largest share of the mode's kinetic energy
  double energy_share = 0.0;  ///< that share, 0..1
  int half_waves = 0;     ///< sign changes + 1 of w along that line (amplitudes < 2 % ignored)
  std::string text;       ///< e.g. "vertical bending of 'girder_2', 1 half-wave"
};

std::vector<ModeDescription> describeModes(const StructuralModel& model, const ModalResult& modes);

}  // namespace vbi
