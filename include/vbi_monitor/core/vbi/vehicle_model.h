// A vehicle as a linear multibody system in the vertical plane: rigid bodies (bounce, optional
// pitch), wheels (one vertical DOF each, in contact with the rail) and suspensions between them.
// Rigid suspensions (infinite stiffness) are eliminated exactly as constraints.
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

namespace vbi {

/// Longitudinal coordinates on a vehicle are measured from its first (leading) axle, positive
/// forward (the direction of travel, REP-103 x), so wheels and bodies sit at x <= 0.
/// Vertical displacements are positive up; pitch theta is about the REP-103 y axis (left), so a
/// point at x on a body moves by z - (x - x_body) theta.
class VehicleModel {
 public:
  static constexpr double kRigid = std::numeric_limits<double>::infinity();

  explicit VehicleModel(std::string type_name = "vehicle") : type_(std::move(type_name)) {}

  /// A rigid body with bounce, and pitch if pitch_inertia > 0. mass in kg, inertia in kg m^2.
  int addBody(const std::string& name, double mass, double pitch_inertia, double x_center);
  /// A wheel (or wheelset) in contact with the rail at x <= 0; mass may be 0.
  int addWheel(double mass, double x);
  /// Suspension between a point on body `upper` and either a point on body `lower_body` or a
  /// wheel (lower_wheel). stiffness N/m (kRigid allowed), damping N s/m.
  void addSuspensionToWheel(int upper, double x_on_upper, int wheel, double stiffness,
                            double damping);
  void addSuspensionToBody(int upper, double x_on_upper, int lower, double x_on_lower,
                           double stiffness, double damping);
  /// A constant vertical force (N, positive up) on a wheel, besides gravity (a moving force).
  void addWheelForce(int wheel, double force_up);

  /// Builds the reduced matrices. Throws std::invalid_argument naming the problem.
  void finalize();

  const std::string& typeName() const { return type_; }
  int numWheels() const { return static_cast<int>(wheels_.size()); }
  int numBodies() const { return static_cast<int>(bodies_.size()); }
  /// Distances behind the leading axle, m (>= 0), one per wheel.
  std::vector<double> wheelOffsets() const;
  double totalMass() const;
  /// Sum of gravity and applied wheel forces, as a downward load in N (for equilibrium checks).
  double totalWheelLoad(double gravity) const;
  /// N, each wheel's contact force (compression) with the vehicle at rest on a rigid level rail:
  /// the axle loads of the crawling vehicle. After finalize(); they sum to totalWheelLoad().
  Eigen::VectorXd staticWheelLoads(double gravity) const;

  // --- reduced system, q = [free body DOFs; wheel DOFs], after finalize() ---
  int numFreeBodyDofs() const { return static_cast<int>(t_.cols()) - numWheels(); }
  int numReducedDofs() const { return static_cast<int>(t_.cols()); }
  const Eigen::MatrixXd& mass() const { return m_; }
  const Eigen::MatrixXd& damping() const { return c_; }
  const Eigen::MatrixXd& stiffness() const { return k_; }
  /// Reduced external load (gravity g in m/s^2 downward plus the applied wheel forces).
  Eigen::VectorXd externalLoad(double gravity) const;
  /// Full DOFs (bodies' bounce/pitch, then wheels) from reduced ones: u_full = T q.
  const Eigen::MatrixXd& fullFromReduced() const { return t_; }
  /// Names of the full DOFs, e.g. "body.bounce", "body.pitch", "wheel0".
  std::vector<std::string> fullDofNames() const;

  /// A rigid body: mass kg, pitch inertia kg m^2, centre x (m, from the leading axle) and its
  /// indices among the full DOFs (pitch -1 if it has none; both -1 before finalize()).
  struct Body {
    std::string name;
    double mass, inertia, x;
    int bounce_dof, pitch_dof;
  };
  const std::vector<Body>& bodies() const { return bodies_; }

 private:
  struct Wheel {
    double mass, x, force;
  };
  struct Suspension {
    int upper;
    double x_upper;
    int lower;  // body index, or wheel index if to_wheel
    bool to_wheel;
    double x_lower;
    double k, c;
  };
  int numFullBodyDofs() const;
  Eigen::RowVectorXd pointRow(int body, double x) const;  // full-DOF row, vertical motion
  Eigen::RowVectorXd wheelRow(int wheel) const;

  std::string type_;
  std::vector<Body> bodies_;
  std::vector<Wheel> wheels_;
  std::vector<Suspension> suspensions_;
  bool finalized_ = false;
  Eigen::MatrixXd m_, c_, k_, t_;
  Eigen::VectorXd full_mass_diag_;  // for gravity
  Eigen::VectorXd full_applied_;    // applied forces
};

}  // namespace vbi
