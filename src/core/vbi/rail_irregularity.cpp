#include "vbi_monitor/core/vbi/rail_irregularity.h"

#include <cmath>
#include <random>
#include <stdexcept>

namespace vbi {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double verticalProfilePsd(IrregularitySpectrum s, int fra_class, double omega) {
  const double w2 = omega * omega;
  switch (s) {
    case IrregularitySpectrum::kFra: {
      static const double av[6] = {1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339};
      if (fra_class < 1 || fra_class > 6) {
        throw std::invalid_argument("FRA class must be 1..6");
      }
      const double k = 0.25, oc = 0.8245;
      const double cm2 = k * av[fra_class - 1] * oc * oc / (w2 * (w2 + oc * oc));
      return cm2 * 1e-4;  // cm^2/(rad/m) -> m^2/(rad/m)
    }
    case IrregularitySpectrum::kGermanLowInterference:
    case IrregularitySpectrum::kGermanHighInterference: {
      const double av = s == IrregularitySpectrum::kGermanLowInterference ? 4.032e-7 : 1.080e-6;
      const double oc = 0.8246, orr = 0.0206;
      return av * oc * oc / ((w2 + orr * orr) * (w2 + oc * oc));
    }
  }
  return 0.0;
}

RailIrregularity::RailIrregularity(double x_start, double dx, std::vector<double> samples)
    : x_start_(x_start), dx_(dx), samples_(std::move(samples)) {
  if (!(dx > 0.0)) throw std::invalid_argument("irregularity table spacing must be > 0");
  for (double v : samples_) {
    if (!std::isfinite(v)) throw std::invalid_argument("irregularity sample not finite");
  }
}

RailIrregularity RailIrregularity::fromSpectrum(const SpectrumSampleOptions& o) {
  if (!(o.min_wavelength > 0.0) || !(o.max_wavelength > o.min_wavelength)) {
    throw std::invalid_argument("irregularity: need 0 < min_wavelength < max_wavelength");
  }
  if (o.components < 1) throw std::invalid_argument("irregularity: components must be >= 1");
  if (!(o.x_end > o.x_start) || !(o.dx > 0.0)) {
    throw std::invalid_argument("irregularity: need x_start < x_end and dx > 0");
  }
  const double om_lo = 2.0 * kPi / o.max_wavelength;
  const double om_hi = 2.0 * kPi / o.min_wavelength;
  const double dom = (om_hi - om_lo) / o.components;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * kPi);
  std::vector<double> om(o.components), amp(o.components), ph(o.components);
  for (int k = 0; k < o.components; ++k) {
    om[k] = om_lo + (k + 0.5) * dom;
    amp[k] = o.scale * std::sqrt(2.0 * verticalProfilePsd(o.spectrum, o.fra_class, om[k]) * dom);
    ph[k] = phase(rng);
  }
  const int n = static_cast<int>(std::floor((o.x_end - o.x_start) / o.dx)) + 1;
  std::vector<double> r(n, 0.0);
  const double taper = std::min(o.max_wavelength, 0.25 * (o.x_end - o.x_start));
  for (int i = 0; i < n; ++i) {
    const double x = o.x_start + i * o.dx;
    double s = 0.0;
    for (int k = 0; k < o.components; ++k) s += amp[k] * std::cos(om[k] * x + ph[k]);
    // Hann taper at both ends of the table.
    const double e = std::min(x - o.x_start, o.x_end - x);
    if (e < taper) s *= 0.5 * (1.0 - std::cos(kPi * e / taper));
    r[i] = s;
  }
  return RailIrregularity(o.x_start, o.dx, std::move(r));
}

double RailIrregularity::elevation(double x) const {
  if (samples_.empty()) return 0.0;
  const double u = (x - x_start_) / dx_;
  if (!(u >= 0.0) || u > static_cast<double>(samples_.size() - 1)) return 0.0;
  const size_t i = static_cast<size_t>(u);
  if (i + 1 >= samples_.size()) return samples_.back();
  const double f = u - static_cast<double>(i);
  return (1.0 - f) * samples_[i] + f * samples_[i + 1];
}

}  // namespace vbi
