#include "vbi_monitor/core/fem/rail_bridge_model.h"

#include <sstream>
#include <stdexcept>

namespace vbi {

std::vector<int> RailBridgeModel::trackLines(int track) const {
  if (track < 0 || track >= numTracks()) {
    std::ostringstream os;
    os << "track " << track << " is out of range [0, " << numTracks() - 1 << "]";
    throw std::out_of_range(os.str());
  }
  return {track};
}

bool RailBridgeModel::trackContains(int track, double x) const {
  for (int line : trackLines(track))
    if (!contains({line, x})) return false;
  return true;
}

InterpolationRow RailBridgeModel::trackRow(int track, double x, int derivative) const {
  const std::vector<int> lines = trackLines(track);
  if (lines.size() == 1) return interpolate({lines[0], x}, derivative);
  constexpr int kPerLine = 4;  // a beam element's row
  if (static_cast<int>(lines.size()) * kPerLine > InterpolationRow::kMaxTerms) {
    std::ostringstream os;
    os << "track " << track << " has " << lines.size() << " lines; a wheel's row holds "
       << InterpolationRow::kMaxTerms / kPerLine << " at most";
    throw std::invalid_argument(os.str());
  }
  // A wheelset on the track's rails: each rail carries its share of the contact force, and the
  // wheel's height is the mean of the rails' (a rigid axle, the vehicle planar).
  const double share = 1.0 / static_cast<double>(lines.size());
  InterpolationRow row;
  int k = 0;
  for (int line : lines) {
    const InterpolationRow r = interpolate({line, x}, derivative);
    for (int p = 0; p < kPerLine; ++p, ++k) {
      row.dof[k] = r.dof[p];
      row.weight[k] = share * r.weight[p];
    }
  }
  return row;
}

std::vector<int> RailBridgeModel::trackDofs(int track) const {
  std::vector<int> dofs;
  for (int line : trackLines(track)) {
    const std::vector<int> d = lineDofs(line);
    dofs.insert(dofs.end(), d.begin(), d.end());
  }
  return dofs;
}

}  // namespace vbi
