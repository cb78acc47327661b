#include "vbi_monitor/core/monitoring/scenario_runner.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "vbi_monitor/core/io/config_error.h"

namespace vbi {

ScenarioRunner::ScenarioRunner(Scenario s, double dt_override, double duration_override)
    : ScenarioRunner(std::move(s), dt_override, duration_override, true) {}

ScenarioRunner::ScenarioRunner(Scenario s, OpenEnded) : ScenarioRunner(std::move(s), 0.0, 0.0, false) {}

ScenarioRunner::ScenarioRunner(Scenario s, double dt_override, double duration_override,
                               bool timed)
    : scenario_(std::move(s)) {
  if (dt_override > 0.0) scenario_.dt = dt_override;
  scenario_.requireModelDescribed();
  const bool solid = scenario_.model == BridgeModelKind::k3d;
  if (solid) {
    auto model = std::make_shared<const SolidBridgeModel>(scenario_.buildSolidModel());
    solid_ = model;
    const int track = scenario_.solid_bridge->train_track;
    if (scenario_.solid_bridge->reduction) {
      sim_ = std::make_unique<VbiSimulation>(model, scenario_.buildSolidReduction(*model), track,
                                             scenario_.makeIntegrator(), scenario_.solver,
                                             scenario_.gravity, scenario_.buildIrregularity(),
                                             scenario_.contact_kinematics);
    } else {
      sim_ = std::make_unique<VbiSimulation>(model, track, scenario_.makeIntegrator(),
                                             scenario_.solver, scenario_.gravity,
                                             scenario_.buildIrregularity(),
                                             scenario_.contact_kinematics);
    }
  } else {
    StructuralModel model = scenario_.buildModel();
    const int rail = *model.findLine(scenario_.rail_line);
    if (scenario_.reduction) {
      CraigBamptonReduction reduction = scenario_.buildReduction(model);
      sim_ = std::make_unique<VbiSimulation>(std::move(model), std::move(reduction), rail,
                                             scenario_.makeIntegrator(), scenario_.solver,
                                             scenario_.gravity, scenario_.buildIrregularity(),
                                             scenario_.contact_kinematics);
    } else {
      sim_ = std::make_unique<VbiSimulation>(std::move(model), rail, scenario_.makeIntegrator(),
                                             scenario_.solver, scenario_.gravity,
                                             scenario_.buildIrregularity(),
                                             scenario_.contact_kinematics);
    }
  }
  if (scenario_.train) {
    const auto& t = *scenario_.train;
    const auto offsets = t.vehicleOffsets();
    std::vector<int> ids;
    for (size_t i = 0; i < t.vehicles.size(); ++i) {
      try {
        ids.push_back(sim_->addVehicle(buildVehicle(t.vehicles[i]), t.first_axle_x - offsets[i],
                                       t.speed));
      } catch (const std::invalid_argument& e) {
        throw ConfigError(scenario_.source + ": train.vehicles[" + std::to_string(i) +
                          "] with integrator '" + integratorTypeName(scenario_.integrator) +
                          "': " + e.what());
      }
    }
    if (t.static_start) sim_->placeInStaticEquilibrium(ids);
  }
  if (solid) {
    // A sensor of the 3D model: the deck-top node nearest (x, y), vertical or lateral.
    for (size_t i = 0; i < scenario_.sensors.size(); ++i) {
      const SensorSpec& sp = scenario_.sensors[i];
      const Axis axis = sp.direction == SensorDirection::kLateral ? Axis::kY : Axis::kZ;
      try {
        int node = -1;
        if (sp.node_set.empty()) {
          node = solid_->mesh().nearestDeckNode(sp.x, sp.y);
        } else {
          try {
            node = solid_->mesh().nodeSet(sp.node_set).at(0);
          } catch (const std::out_of_range& e) {
            throw std::invalid_argument(std::string("node_set: ") + e.what());
          }
        }
        sensors_.emplace_back(sp.name, *solid_, node, axis);
      } catch (const std::invalid_argument& e) {
        throw ConfigError(scenario_.source + ": sensors[" + std::to_string(i) + "]: " + e.what());
      }
    }
  } else {
    const StructuralModel& structure = sim_->model();
    for (const auto& sp : scenario_.sensors) {
      sensors_.emplace_back(sp.name, structure, LinePoint{*structure.findLine(sp.line), sp.x});
    }
  }
  auto auto_duration = [&]() {
    return solid ? scenario_.autoDuration(*solid_) : scenario_.autoDuration(sim_->model());
  };
  if (!timed) {
    duration_ = 0.0;  // stepped by the owner, without a set end
  } else if (duration_override > 0.0) {
    duration_ = duration_override;
  } else if (scenario_.duration) {
    duration_ = *scenario_.duration;
  } else {
    if (!scenario_.train) {
      throw ConfigError(scenario_.source +
                        ": time.duration: 'auto' needs a train (give a duration in s)");
    }
    duration_ = auto_duration() + scenario_.free_decay;
  }
}

int ScenarioRunner::numWheels() const {
  int n = 0;
  for (const auto& v : sim_->vehicles()) n += v.model.numWheels();
  return n;
}

std::vector<std::string> ScenarioRunner::columnNames() const {
  std::vector<std::string> c{"t"};
  for (const auto& s : sensors_) {
    c.push_back(s.name() + ".displacement");
    c.push_back(s.name() + ".velocity");
    c.push_back(s.name() + ".acceleration");
  }
  for (int j = 0; j < numWheels(); ++j) c.push_back("wheel" + std::to_string(j) + ".contact_force");
  if (record_vehicle_dofs_) {
    int i = 0;
    for (const auto& v : sim_->vehicles()) {
      const std::string prefix = "vehicle" + std::to_string(i++) + ".";
      for (const auto& name : v.model.fullDofNames()) {
        c.push_back(prefix + name + ".displacement");
        c.push_back(prefix + name + ".acceleration");
      }
    }
  }
  return c;
}

void ScenarioRunner::currentRow(std::vector<double>& row) const {
  row.clear();
  row.push_back(sim_->time());
  for (const auto& s : sensors_) {
    const SensorReading r = sim_->readPoint(s.row());
    row.push_back(r.displacement);
    row.push_back(r.velocity);
    row.push_back(r.acceleration);
  }
  for (const auto& v : sim_->vehicles())
    for (int j = 0; j < v.contact_force.size(); ++j) row.push_back(v.contact_force[j]);
  if (record_vehicle_dofs_) {
    for (const auto& v : sim_->vehicles()) {
      const Eigen::VectorXd u = v.fullDisplacement(), a = v.fullAcceleration();
      for (int k = 0; k < u.size(); ++k) {
        row.push_back(u[k]);
        row.push_back(a[k]);
      }
    }
  }
}

RunSummary ScenarioRunner::run(const std::function<void(const std::vector<double>&)>& on_row,
                               const std::function<void(double)>& on_progress) {
  RunSummary sum;
  for (const auto& s : sensors_) sum.sensors.push_back({s.name(), {}, {}, {}});
  const long n_steps = static_cast<long>(std::ceil(duration_ / scenario_.dt - 1e-9));
  std::vector<double> row;
  const int num_wheels = numWheels();
  auto record = [&]() {
    currentRow(row);
    const double t = row[0];
    for (size_t i = 0; i < sensors_.size(); ++i) {
      sum.sensors[i].displacement.update(row[1 + 3 * i], t);
      sum.sensors[i].velocity.update(row[2 + 3 * i], t);
      sum.sensors[i].acceleration.update(row[3 + 3 * i], t);
    }
    const size_t first_force = 1 + 3 * sensors_.size();
    for (size_t k = first_force; k < first_force + static_cast<size_t>(num_wheels); ++k) {
      sum.max_contact_force = std::max(sum.max_contact_force, row[k]);
      sum.min_contact_force = std::min(sum.min_contact_force, row[k]);
    }
    if (on_row) on_row(row);
  };
  if (numWheels() > 0) sum.min_contact_force = std::numeric_limits<double>::infinity();
  record();
  const auto start = std::chrono::steady_clock::now();
  const long progress_every = std::max(1L, n_steps / 100);
  for (long i = 0; i < n_steps; ++i) {
    sim_->step();
    if (!sim_->coordinates().allFinite()) {
      std::ostringstream os;
      os << "the simulation diverged at t = " << sim_->time()
         << " s (non-finite bridge state); try a smaller dt or more algorithmic damping "
            "(integrator.alpha closer to -1/3)";
      throw std::runtime_error(os.str());
    }
    record();
    if (on_progress && (i + 1) % progress_every == 0) {
      on_progress(static_cast<double>(i + 1) / n_steps);
    }
  }
  sum.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sum.steps = n_steps;
  sum.simulated_time = sim_->time();
  for (const auto& v : sim_->vehicles()) {
    for (const auto& lo : v.lift_off) {
      sum.lift_off_events += lo.events;
      sum.lift_off_steps += lo.tension_steps;
    }
  }
  if (!std::isfinite(sum.min_contact_force)) sum.min_contact_force = 0.0;
  return sum;
}

ModalResult ScenarioRunner::eigenAnalysis() const {
  EigenAnalysisOptions o;
  o.num_modes = scenario_.num_modes;
  const RailBridgeModel& structure = sim_->bridge();
  return computeModes(structure.stiffnessMatrix(), structure.massMatrix(), o);
}

ModalResult ScenarioRunner::steppedEigenAnalysis() const {
  const CraigBamptonReduction* r = sim_->reduction();
  if (!r) return eigenAnalysis();
  EigenAnalysisOptions o;
  o.num_modes = scenario_.num_modes;
  // A small reduced model is solved dense: its modal block couples densely to the boundary, and
  // the shift-invert iteration did not converge on one (the 12 m test span at 60 Hz, 846 DOFs).
  o.dense_limit = 2000;
  ModalResult m = computeModes(r->stiffnessMatrix(), r->massMatrix(), o);
  Eigen::MatrixXd shapes(r->numFullDofs(), m.shapes.cols());
  for (Eigen::Index i = 0; i < m.shapes.cols(); ++i) {
    shapes.col(i) = r->recover(Eigen::VectorXd(m.shapes.col(i)));
  }
  m.shapes = std::move(shapes);
  return m;
}

}  // namespace vbi
