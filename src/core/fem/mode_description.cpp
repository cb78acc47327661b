#include "vbi_monitor/core/fem/mode_description.h"

#include <cmath>

namespace vbi {

std::vector<ModeDescription> describeModes(const StructuralModel& model, const ModalResult& modes) {
  std::vector<ModeDescription> out;
  const auto& lines = model.lines();
  for (int m = 0; m < modes.shapes.cols(); ++m) {
    const Eigen::VectorXd phi = modes.shapes.col(m);
    // Vertical displacement at every node of every line, and each line's share of the mode's
    // kinetic energy (m w^2 integrated along it): the line that carries the mode, not a light
    // one riding on it, names the mode.
    int best = -1;
    double best_energy = -1.0, total_energy = 0.0, best_amp = 0.0;
    std::vector<std::vector<double>> w(lines.size());
    for (size_t l = 0; l < lines.size(); ++l) {
      const auto& line = lines[l];
      double energy = 0.0, amp = 0.0;
      for (size_t k = 0; k < line.node_x.size(); ++k) {
        const int r = model.reducedIndex(2 * (line.first_node + static_cast<int>(k)));
        w[l].push_back(r >= 0 ? phi[r] : 0.0);
        amp = std::max(amp, std::abs(w[l].back()));
      }
      for (size_t e = 0; e + 1 < line.node_x.size(); ++e) {
        const double le = line.node_x[e + 1] - line.node_x[e];
        energy += 0.5 * line.sections[e].mass_per_length * le *
                  (w[l][e] * w[l][e] + w[l][e + 1] * w[l][e + 1]);
      }
      total_energy += energy;
      if (energy > best_energy) {
        best_energy = energy;
        best = static_cast<int>(l);
        best_amp = amp;
      }
    }
    ModeDescription d;
    if (best < 0 || best_amp <= 0.0 || !(total_energy > 0.0)) {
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
    d.energy_share = best_energy / total_energy;
    d.text = "vertical bending of '" + d.line + "', " + std::to_string(d.half_waves) +
             (d.half_waves == 1 ? " half-wave" : " half-waves") + " (" +
             std::to_string(static_cast<int>(std::lround(100.0 * d.energy_share))) +
             " % of the kinetic energy)";
    out.push_back(d);
  }
  return out;
}

}  // namespace vbi
