// The coupled vehicle-bridge time stepping: bridge and vehicles advanced together by the same
// Newmark/HHT-alpha scheme, the vehicles condensed into the elements that carry their wheels
// (the VBI element), rigid wheel-rail contact with a rail irregularity under each wheel.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "vbi_monitor/core/vbi/bridge_solver.h"
#include "vbi_monitor/core/vbi/rail_irregularity.h"
#include "vbi_monitor/core/vbi/sensor.h"
#include "vbi_monitor/core/fem/craig_bampton_reduction.h"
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

class VbiSimulation {
 public:
  /// model: the bridge (and approach track), assembled; the simulation owns it. rail_line: the
  /// line the wheels run on. Wheels outside that line's extent roll on rigid ground following
  /// the irregularity.
  VbiSimulation(StructuralModel model, int rail_line,
                const TimeIntegrator& integrator, CouplingSolver solver, double gravity,
                RailIrregularity irregularity = {});
  /// The same, stepping the reduced bridge: `reduction` of this model's M, C, K, with every DOF
  /// of the rail line on its boundary (kept physical), so the wheels act on physical rail DOFs
  /// as before; the rest of the structure moves in the reduction's coordinates. Throws
  /// std::invalid_argument if the reduction is of another size or a rail DOF is not on its
  /// boundary.
  VbiSimulation(StructuralModel model, CraigBamptonReduction reduction, int rail_line,
                const TimeIntegrator& integrator, CouplingSolver solver, double gravity,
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

  /// The reduction the bridge is stepped in, or nullptr for the full model.
  const CraigBamptonReduction* reduction() const { return reduction_ ? &*reduction_ : nullptr; }
  /// Size of the stepped state: model().numDofs() for the full model, the reduction's
  /// numReducedDofs() for a reduced one.
  int stateSize() const { return static_cast<int>(d_.size()); }
  /// The stepped state (the model's DOFs, or the reduced coordinates [boundary; modal]).
  const Eigen::VectorXd& coordinates() const { return d_; }
  const Eigen::VectorXd& coordinateVelocities() const { return v_; }
  const Eigen::VectorXd& coordinateAccelerations() const { return a_; }
  /// Physical DOFs of model() (for a reduced bridge recovered from the coordinates when first
  /// asked for after a step: one product with the reduction's T, so readPoint() is the cheap way
  /// to follow a few points).
  const Eigen::VectorXd& displacement() const { return physical(d_, phys_d_); }
  const Eigen::VectorXd& velocity() const { return physical(v_, phys_v_); }
  const Eigen::VectorXd& acceleration() const { return physical(a_, phys_a_); }
  /// Displacement, velocity and acceleration of a row of model() (e.g. a sensor's), from the
  /// stepped state alone.
  SensorReading readPoint(const InterpolationRow& model_row) const;
  /// True if the stepped displacements and velocities are all finite.
  bool stateFinite() const { return d_.allFinite() && v_.allFinite(); }
  const std::vector<MovingVehicle>& vehicles() const { return vehicles_; }
  /// True while any wheel is on the rail line.
  bool anyWheelOnRail() const;
  /// Sets the stepped bridge state (e.g. an initial static deflection, or rest); sizes must match
  /// stateSize().
  void setBridgeState(const Eigen::VectorXd& d, const Eigen::VectorXd& v, const Eigen::VectorXd& a);

 private:
  // Physical vectors recovered from a reduced state, each valid while its stamp equals
  // version_ (counts the changes of the state).
  struct PhysicalCache {
    Eigen::VectorXd x;
    long stamp = -1;
  };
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
  /// The matrices the bridge is stepped with (the model's or the reduction's).
  const SparseMatrix& stepMass() const;
  const SparseMatrix& stepDamping() const;
  const SparseMatrix& stepStiffness() const;
  void start(CouplingSolver solver, double gravity);
  /// The physical vector of a stepped one: itself for the full model, else T x in cache.
  const Eigen::VectorXd& physical(const Eigen::VectorXd& x, PhysicalCache& cache) const;
  /// The wheels of mv at time t: their rows (appended to rows) and the rail irregularity under
  /// them (m, into irregularity, one per wheel).
  void locateWheels(const MovingVehicle& mv, double t, std::vector<InterpolationRow>& rows,
                    Eigen::Ref<Eigen::VectorXd> irregularity) const;
  /// Sets a vehicle at rest in static equilibrium on the rail as it is now (wheel rows, body
  /// DOFs, zero rates, contact forces); rest: its static condensation.
  void restOnRail(MovingVehicle& mv, const VehicleCondensation& rest) const;

  StructuralModel model_;
  std::optional<CraigBamptonReduction> reduction_;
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
  // Physical vectors recovered from a reduced state (see PhysicalCache).
  mutable PhysicalCache phys_d_, phys_v_, phys_a_;
  long version_ = 0;
  // The step's work space (the bridge's and all wheels'), kept so a step does not allocate.
  Eigen::VectorXd hm_, hc_, hk_, rhs_b_, d1_;
  std::vector<InterpolationRow> rows_;
  Eigen::MatrixXd s_all_;
  Eigen::VectorXd h_all_, g_all_, r_all_;
};

}  // namespace vbi
