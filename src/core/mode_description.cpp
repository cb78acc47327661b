#include "vbi_monitor/core/mode_description.h"

#include <cmath>

namespace vbi {

std::vector<ModeDescription> describeModes(StructuralModel& model, const ModalResult& modes) {
  std::vector<ModeDescription> out;
  const auto& lines = model.lines();
  for (int m = 0; m < modes.shapes.cols(); ++m) {
    const Eigen::VectorXd phi = modes.shapes.col(m);
    // Vertical displacement at every node of every line.
    int best = -1;
    double best_amp = -1.0;
    std::vector<std::vector<double>> w(lines.size());
    for (size_t l = 0; l < lines.size(); ++l) {
      for (size_t k = 0; k < lines[l].node_x.size(); ++k) {
        const int r = model.reducedIndex(2 * (lines[l].first_node + static_cast<int>(k)));
        w[l].push_back(r >= 0 ? phi[r] : 0.0);
        if (std::abs(w[l].back()) > best_amp) {
          best_amp = std::abs(w[l].back());
          best = static_cast<int>(l);
        }
      }
    }
    ModeDescription d;
    if (best < 0 || best_amp <= 0.0) {
      d.text = "no vertical motion";
      out.push_back(d);
      continue;
    }
    d.line = lines[best].name;
    int sign = 0, changes = 0;
    for (double v : w[best]) {
      if (std::abs(v) < 0.02 * best_amp) continue;
      const int s = v > 0 ? 1 : -1;
      if (sign != 0 && s != sign) ++changes;
      sign = s;
    }
    d.half_waves = changes + 1;
    d.text = "vertical bending of '" + d.line + "', " + std::to_string(d.half_waves) +
             (d.half_waves == 1 ? " half-wave" : " half-waves");
    out.push_back(d);
  }
  return out;
}

}  // namespace vbi
