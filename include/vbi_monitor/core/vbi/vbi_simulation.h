// The coupled vehicle-bridge time stepping: bridge and vehicles advanced together by the same
// Newmark/HHT-alpha scheme, the vehicles condensed into the elements that carry their wheels
// (the VBI element), rigid wheel-rail contact with a rail irregularity under each wheel.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <utility>
#include <vector>

#include "vbi_monitor/core/vbi/bridge_solver.h"
#include "vbi_monitor/core/vbi/rail_irregularity.h"
#include "vbi_monitor/core/fem/structural_model.h"
#include "vbi_monitor/core/fem/time_integrator.h"
#include "vbi_monitor/core/vbi/vehicle_condensation.h"
#include "vbi_monitor/core/vbi/vehicle_model.h"

namespace vbi {

/// Lift-off bookkeeping of one wheel: the rigid-contact model keeps the wheel on the rail, so a
/// tensile contact force is not hidden but counted here.
struct LiftOffStats {
  long tension_steps = 0;  ///< steps with contact force < 0
  long events = 0;         ///< transitions from compression to tension
  double min_force = 0.0;  ///< N, most tensile (or least compressive) force seen
};

/// One vehicle travelling at constant speed along the rail line.
struct MovingVehicle {
  int id = 0;
  VehicleModel model;
  double speed = 0.0;          ///< m/s, > 0 (towards +x)
  double x_front_start = 0.0;  ///< m, leading axle at t_start
  double t_start = 0.0;        ///< s
  Eigen::VectorXd q, qd, qdd;  ///< reduced DOFs [free bodies; wheels], m or rad, and rates
  Eigen::VectorXd contact_force;            ///< N per wheel, positive = compression
  std::vector<InterpolationRow> wheel_rows;  ///< at the current step
  std::vector<LiftOffStats> lift_off;        ///< per wheel
  std::vector<double> wheel_offsets;         ///< m behind the leading axle
  Eigen::VectorXd external_load;             ///< reduced gravity + applied loads (constant)

  double frontPosition(double t) const { return x_front_start + speed * (t - t_start); }
  double wheelPosition(int j, double t) const { return frontPosition(t) - wheel_offsets[j]; }
  /// Full DOFs (body bounce/pitch then wheels) from the reduced ones.
  Eigen::VectorXd fullDisplacement() const { return model.fullFromReduced() * q; }
  Eigen::VectorXd fullVelocity() const { return model.fullFromReduced() * qd; }
  Eigen::VectorXd fullAcceleration() const { return model.fullFromReduced() * qdd; }
};

/// The bridge's effective matrix of a step, a M + b C + c K with the integrator's coefficients:
/// what the bridge solver factors.
SparseMatrix effectiveMatrix(const StructuralModel& model, const TimeIntegrator& integrator);

class VbiSimulation {
 public:
  /// model: the bridge (and approach track), assembled; the simulation owns it. rail_line: the
  /// line the wheels run on. Wheels outside that line's extent roll on rigid ground following
  /// the irregularity.
  VbiSimulation(StructuralModel model, int rail_line,
                const TimeIntegrator& integrator, CouplingSolver solver, double gravity,
                RailIrregularity irregularity = {});
  /// The same with a solver made beforehand for effectiveMatrix(model, integrator) (e.g. from a
  /// factor shared by many runs); throws std::invalid_argument if its size is not the model's.
  VbiSimulation(StructuralModel model, int rail_line, const TimeIntegrator& integrator,
                std::unique_ptr<BridgeSolver> solver, double gravity,
                RailIrregularity irregularity = {});

  /// Adds a vehicle now, leading axle at x_front (m), in static equilibrium on the rail as it is.
  /// Returns its id.
  int addVehicle(VehicleModel vehicle, double x_front, double speed);
  /// Puts the given vehicles and the structure under them in static equilibrium, by
  /// superposition: the structure's static deflection under these vehicles' weight (with their
  /// suspensions) is added to its current state, and the vehicles are set at rest on the rail
  /// so deflected. A train placed on a flexible approach track then starts without the
  /// transient (and the spurious lift-off) of loads applied suddenly.
  void placeInStaticEquilibrium(const std::vector<int>& vehicle_ids);
  /// Removes a vehicle (e.g. once it has left); returns false if there is no such id.
  bool removeVehicle(int id);

  void step();
  /// Sets the simulated time (s), e.g. so a restarted simulator continues the clock of the run
  /// it replaces. Only with no vehicle on the model (their positions follow the clock): throws
  /// std::logic_error otherwise, std::invalid_argument for a non-finite or negative time.
  void resetClock(double t);

  double time() const { return t_; }
  long stepCount() const { return steps_; }
  const TimeIntegrator& integrator() const { return integrator_; }
  const StructuralModel& model() const { return model_; }
  int railLine() const { return rail_line_; }
  const RailIrregularity& irregularity() const { return irregularity_; }
  const BridgeSolver& bridgeSolver() const { return *solver_; }

  const Eigen::VectorXd& displacement() const { return d_; }
  const Eigen::VectorXd& velocity() const { return v_; }
  const Eigen::VectorXd& acceleration() const { return a_; }
  const std::vector<MovingVehicle>& vehicles() const { return vehicles_; }
  /// True while any wheel is on the rail line.
  bool anyWheelOnRail() const;
  /// Sets the bridge state (e.g. an initial static deflection); sizes must match numDofs().
  void setBridgeState(const Eigen::VectorXd& d, const Eigen::VectorXd& v, const Eigen::VectorXd& a);

 private:
  /// A vehicle's condensations: the time step's and the static one (Khat_v = K); and the step's
  /// work space for it, kept so a step does not allocate.
  struct Condensations {
    Condensations(VehicleCondensation step_cond, VehicleCondensation rest_cond)
        : step(std::move(step_cond)), rest(std::move(rest_cond)) {}
    VehicleCondensation step;
    VehicleCondensation rest;
    Eigen::VectorXd hm, hc, hk, rhs, g, w, q1, previous_force;
  };

  InterpolationRow wheelRow(double x) const;
  /// The wheels of mv at time t: their rows (appended to rows) and the rail irregularity under
  /// them (m, into irregularity, one per wheel).
  void locateWheels(const MovingVehicle& mv, double t, std::vector<InterpolationRow>& rows,
                    Eigen::Ref<Eigen::VectorXd> irregularity) const;
  /// Sets a vehicle at rest in static equilibrium on the rail as it is now (wheel rows, body
  /// DOFs, zero rates, contact forces); rest: its static condensation.
  void restOnRail(MovingVehicle& mv, const VehicleCondensation& rest) const;

  StructuralModel model_;
  int rail_line_;
  TimeIntegrator integrator_;
  double gravity_;
  RailIrregularity irregularity_;
  std::unique_ptr<BridgeSolver> solver_;
  Eigen::VectorXd d_, v_, a_;
  double t_ = 0.0;
  long steps_ = 0;
  int next_id_ = 0;
  std::vector<MovingVehicle> vehicles_;
  std::vector<Condensations> condensations_;  // parallel to vehicles_
  // The step's work space (the bridge's and all wheels'), kept so a step does not allocate.
  Eigen::VectorXd hm_, hc_, hk_, rhs_b_, d1_;
  std::vector<InterpolationRow> rows_;
  Eigen::MatrixXd s_all_;
  Eigen::VectorXd h_all_, g_all_, r_all_;
};

}  // namespace vbi
