// A reference solution, independent of the finite elements: moving constant forces on a simply
// supported Euler-Bernoulli beam by modal superposition, each mode's equation solved exactly.
// It verifies the FE moving-force runs (the EN 1991-2 dynamic check's model); nothing in the
// simulation uses it.
//
// w(x, t) = sum_n q_n(t) sin(n pi x / L), positive up, forces downwards;
//   q_n'' + 2 zeta_n w_n q_n' + w_n^2 q_n = -(2 / (m L)) sum_j P_j sin(n pi x_j(t) / L)
// over the axles j on the span (0 <= x_j <= L), w_n = (n pi / L)^2 sqrt(EI / m). Between two
// axle entries or exits the right side of mode n is one sinusoid of frequency n pi v / L, so the
// mode is advanced exactly from event to event (harmonic particular solution plus the free
// damped vibration matching the state) and evaluated exactly at the requested times.
#pragma once

#include <vector>

namespace vbi {

struct SimplySupportedBeam {
  double length = 0.0;             ///< L, m
  double flexural_rigidity = 0.0;  ///< EI, N m^2
  double mass_per_length = 0.0;    ///< m, kg/m
  /// rad/s, mode n = 1, 2, ... of the Euler-Bernoulli beam.
  double circularFrequency(int n) const;
};

/// Damping of mode n: zeta_n = modal_ratio + rayleigh_mass / (2 w_n) + rayleigh_stiffness w_n / 2,
/// i.e. a constant modal ratio and/or the modal ratios of Rayleigh damping C = a M + b K.
struct ModalDamping {
  double modal_ratio = 0.0;
  double rayleigh_mass = 0.0;       ///< a, 1/s
  double rayleigh_stiffness = 0.0;  ///< b, s
  double ratio(double omega) const {
    return modal_ratio + rayleigh_mass / (2.0 * omega) + 0.5 * rayleigh_stiffness * omega;
  }
};

/// Forces P_j (N) at offsets o_j (m behind the leading axle), the leading axle at x_front_start
/// (m, on the beam's axis: the span is 0..L) at t = 0, all at `speed` (m/s, > 0); the beam at
/// rest at t = 0.
struct MovingForces {
  std::vector<double> offsets;
  std::vector<double> loads;
  double x_front_start = 0.0;
  double speed = 0.0;
};

struct ModalResponse {
  std::vector<double> time;          ///< s, as requested
  std::vector<double> displacement;  ///< m, positive up
  std::vector<double> velocity;      ///< m/s
  std::vector<double> acceleration;  ///< m/s^2
};

/// The response at x (m, 0..L) at the given times (s, >= 0, increasing), with the first `modes`
/// modes. Throws std::invalid_argument for a bad beam, forces, times, x or modes, or a mode whose
/// damping ratio is within 1e-6 of critical (the two-root solution used is singular there).
ModalResponse modalMovingForceResponse(const SimplySupportedBeam& beam, const MovingForces& forces,
                                       const ModalDamping& damping, int modes, double x,
                                       const std::vector<double>& times);

}  // namespace vbi
