#include "vbi_monitor/ros/simulator_node.h"

#include <geometry_msgs/Vector3Stamped.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "vbi_monitor/ModalFrequencies.h"
#include "vbi_monitor/PassageEvent.h"
#include "vbi_monitor/core/fem/mode_description.h"
#include "vbi_monitor/core/io/scenario_loader.h"
#include "vbi_monitor/ros/checkpoint_param.h"
#include "vbi_monitor/ros/message_conversion.h"
#include "vbi_monitor/ros/parameters.h"

namespace vbi_ros {

namespace {
constexpr double kGravity = 9.80665;  // standard gravity for the specific force, m/s^2
// Simulated time starts here under /use_sim_time: ros::Time 0 means "no clock yet" in ROS.
const ros::Time kSimTimeOrigin(1.0);
// The restart checkpoint, under the node's private namespace.
const char* const kCheckpointKey = "checkpoint";
}  // namespace

SimulatorNode::SimulatorNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  using vbi::Range;
  p_.scenario = existingFileParam(pnh_, "scenario", "", true);
  p_.sensor_rate = numberParam(pnh_, "sensor_rate", 100.0, Range::positive(), "Hz");
  p_.real_time_factor = numberParam(pnh_, "real_time_factor", 1.0, Range::nonNegative());
  p_.include_gravity = boolParam(pnh_, "include_gravity", false);
  p_.acceleration_noise = numberParam(pnh_, "noise/acceleration_std", 0.0, Range::nonNegative(),
                                      "m/s^2");
  p_.velocity_noise = numberParam(pnh_, "noise/velocity_std", 0.0, Range::nonNegative(), "m/s");
  p_.noise_seed = intParam(pnh_, "noise/seed", 1, 0, 2147483647);
  p_.free_decay = numberParam(pnh_, "free_decay", 10.0, Range::nonNegative(), "s");
  p_.approach_distance = numberParam(pnh_, "approach_distance", 1.0, Range::positive(), "m");
  p_.play_scenario_train = boolParam(pnh_, "play_scenario_train", false);
  p_.min_subscribers = intParam(pnh_, "min_subscribers", 0, 0, 1000);
  p_.wait_for_passages = intParam(pnh_, "wait_for_passages", 0, 0, 1000000);
  p_.wait_timeout = numberParam(pnh_, "wait_timeout", 30.0, Range::nonNegative(), "s");
  p_.max_duration = numberParam(pnh_, "max_duration", 0.0, Range::nonNegative(), "s");
  p_.frame_prefix = stringParam(pnh_, "frame_prefix", "");
  p_.resume = boolParam(pnh_, "resume", true);
  p_.linger = numberParam(pnh_, "linger", 1.0, Range{0, 600, true, true}, "s");
  p_.checkpoint_period = numberParam(pnh_, "checkpoint_period", 0.5, Range{0.05, 60, true, true}, "s");

  sim_time_ = false;
  ros::param::get("/use_sim_time", sim_time_);
  if (!sim_time_ && p_.real_time_factor != 1.0) {
    std::ostringstream os;
    os << "parameter " << paramName(pnh_, "real_time_factor") << " = " << p_.real_time_factor
       << " needs /use_sim_time true (on the wall clock only 1.0 keeps stamps at acquisition "
          "time)";
    throw std::runtime_error(os.str());
  }

  vbi::Scenario sc;
  try {
    sc = vbi::loadScenario(p_.scenario);
  } catch (const vbi::ConfigError& e) {
    throw std::runtime_error(std::string("scenario: ") + e.what());
  }
  std::optional<vbi::TrainSpec> scenario_train = sc.train;
  if (!p_.play_scenario_train) {
    sc.train.reset();
    sc.duration = 1.0;  // the node runs until shutdown; the scenario's duration is not used
  }
  runner_ = std::make_unique<vbi::ScenarioRunner>(sc);
  auto& sim = runner_->simulation();
  const double dt = sim.integrator().dt();
  const double ratio = 1.0 / (p_.sensor_rate * dt);
  decimation_ = static_cast<int>(std::lround(ratio));
  if (decimation_ < 1 || std::abs(ratio - decimation_) > 1e-6 * ratio) {
    std::ostringstream os;
    os << "parameter " << paramName(pnh_, "sensor_rate") << " = " << p_.sensor_rate
       << " Hz must divide the simulation rate 1/dt = " << 1.0 / dt
       << " Hz (accepted: " << 1.0 / dt << "/k Hz for a whole k)";
    throw std::runtime_error(os.str());
  }

  const auto [scenario_start, scenario_end] = sc.bridgeExtent(sim.model());
  p_.bridge_start = numberParam(pnh_, "bridge_start", scenario_start, Range::any(), "m");
  p_.bridge_end = numberParam(pnh_, "bridge_end", scenario_end,
                              Range{p_.bridge_start, INFINITY, false, true}, "m");
  passages_ = std::make_unique<vbi::PassageManager>(
      sim, vbi::PassageManagerOptions{p_.bridge_start, p_.bridge_end, p_.approach_distance,
                                      p_.free_decay});
  if (p_.play_scenario_train && scenario_train) {
    vbi::PassageRequest r;
    r.id = 0;
    r.train_id = sc.name;
    r.speed = scenario_train->speed;
    r.entry_time = (p_.bridge_start - scenario_train->first_axle_x) / scenario_train->speed;
    r.vehicles = scenario_train->vehicles;
    std::vector<int> ids;
    for (const auto& v : sim.vehicles()) ids.push_back(v.id);
    passages_->track(r, ids);
  }
  rng_.seed(static_cast<std::uint64_t>(p_.noise_seed));

  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  event_pub_ = nh_.advertise<vbi_monitor::PassageEvent>("passage_events", 100);
  modal_pub_ = nh_.advertise<vbi_monitor::ModalFrequencies>("modal_frequencies", 1, true);
  for (const auto& s : runner_->sensors()) {
    imu_pubs_.push_back(nh_.advertise<sensor_msgs::Imu>("sensors/" + s.name() + "/imu", 1000));
    velocity_pubs_.push_back(
        nh_.advertise<geometry_msgs::Vector3Stamped>("sensors/" + s.name() + "/velocity", 1000));
  }
  // Up to 1000 queued passages: a scheduler publishing a whole timetable at once loses none.
  passage_sub_ = nh_.subscribe("passages", 1000, &SimulatorNode::onPassage, this);

  updater_.setHardwareID("vbi_simulator: " + sc.name);
  updater_.add("simulation", this, &SimulatorNode::diagnose);
  ROS_INFO("vbi_simulator: scenario '%s' (%s), %d DOFs, %zu sensor(s) at %.6g Hz, dt %.6g s, %s",
           sc.name.c_str(), p_.scenario.c_str(), sim.model().numDofs(), runner_->sensors().size(),
           p_.sensor_rate, dt, sim_time_ ? "publishing /clock" : "on the wall clock");
}

double SimulatorNode::samplePeriod() const {
  return decimation_ * runner_->simulation().integrator().dt();
}

void SimulatorNode::writeCheckpoint() {
  auto& sim = runner_->simulation();
  vbi::SimulatorCheckpoint c;
  c.origin = origin_.toSec();
  c.last_stamp = stamp(sim.time()).toSec();
  const ros::WallTime now = ros::WallTime::now();
  c.wall_time = now.toSec();
  if (sim_time_) {
    // An upper bound of how fast it runs: requested, last measured, and average so far.
    const double elapsed = (now - run_wall0_).toSec();
    const double run = sim.time() - run_t0_;
    c.pace = std::max({p_.real_time_factor, rtf_achieved_, elapsed > 0.0 ? run / elapsed : 0.0});
  } else {
    c.pace = 1.0;
  }
  if (holding_) {
    // Not yet running: the listeners still awaited are the ones to wait for again.
    c.event_subscribers = event_listeners_;
    c.sample_subscribers = sample_listeners_;
  } else {
    c.event_subscribers = static_cast<int>(event_pub_.getNumSubscribers());
    c.sample_subscribers = 1000000;
    for (size_t i = 0; i < imu_pubs_.size(); ++i) {
      c.sample_subscribers = std::min<int>(c.sample_subscribers, imu_pubs_[i].getNumSubscribers());
      c.sample_subscribers = std::min<int>(c.sample_subscribers, velocity_pubs_[i].getNumSubscribers());
    }
    if (imu_pubs_.empty()) c.sample_subscribers = 0;
  }
  c.open_passages = unreported_;  // a lost run's passages, until reported
  for (const auto& o : passages_->openPassages()) c.open_passages.push_back(o);
  storeCheckpoint(pnh_, kCheckpointKey, c);
  checkpoint_wall_ = now;
  checkpoint_dirty_ = false;
}

void SimulatorNode::publishModalFrequencies() {
  vbi_monitor::ModalFrequencies m;
  m.header.stamp = stamp(runner_->simulation().time());
  const vbi::ModalResult modes = runner_->eigenAnalysis();
  const auto desc = vbi::describeModes(runner_->simulation().model(), modes);
  for (const auto& s : runner_->sensors()) m.sensor_names.push_back(s.name());
  for (int i = 0; i < modes.frequencies_hz.size(); ++i) {
    m.frequencies.push_back(modes.frequencies_hz[i]);
    m.descriptions.push_back(desc[i].text);
    const Eigen::VectorXd phi = modes.shapes.col(i);
    for (const auto& s : runner_->sensors()) {
      m.sensor_amplitudes.push_back(s.read(phi, phi, phi).displacement);
    }
  }
  modal_pub_.publish(m);
  std::ostringstream os;
  for (double f : m.frequencies) os << " " << f;
  ROS_INFO("vbi_simulator: eigenfrequencies (Hz):%s", os.str().c_str());
}

void SimulatorNode::onPassage(const vbi_monitor::TrainPassage::ConstPtr& msg) {
  vbi::PassageEventRecord ev;
  try {
    ev = passages_->submit(fromMessage(*msg, origin_));
  } catch (const std::exception& e) {
    ev = {msg->passage_id, msg->train_id, vbi::PassageEventType::kRefused,
          runner_->simulation().time(), e.what()};
  }
  if (ev.type == vbi::PassageEventType::kRefused) {
    ++passages_refused_;
    last_refusal_ = "passage " + std::to_string(ev.id) + ": " + ev.detail;
    ROS_WARN("vbi_simulator: refused passage %u (%s): %s", ev.id, ev.train_id.c_str(),
             ev.detail.c_str());
  } else {
    ++passages_accepted_;
    ROS_INFO("vbi_simulator: passage %u (%s) scheduled: %s", ev.id, ev.train_id.c_str(),
             ev.detail.c_str());
  }
  publishEvents({ev});
}

void SimulatorNode::publishEvents(const std::vector<vbi::PassageEventRecord>& events) {
  for (const auto& e : events) {
    vbi_monitor::PassageEvent m;
    m.header.stamp = stamp(e.time);
    m.passage_id = e.id;
    m.train_id = e.train_id;
    m.event = toMessage(e.type);
    m.detail = e.detail;
    event_pub_.publish(m);
    if (e.type != vbi::PassageEventType::kScheduled && e.type != vbi::PassageEventType::kRefused) {
      ROS_INFO("vbi_simulator: passage %u %s at %.3f s", e.id, eventName(m.event),
               m.header.stamp.toSec());
    }
  }
}

void SimulatorNode::publishSamples() {
  auto& sim = runner_->simulation();
  const ros::Time t = stamp(sim.time());
  const auto& sensors = runner_->sensors();
  for (size_t i = 0; i < sensors.size(); ++i) {
    const vbi::SensorReading r =
        sensors[i].read(sim.displacement(), sim.velocity(), sim.acceleration());
    double acc = r.acceleration + (p_.include_gravity ? kGravity : 0.0);
    double vel = r.velocity;
    if (p_.acceleration_noise > 0.0) acc += p_.acceleration_noise * normal_(rng_);
    if (p_.velocity_noise > 0.0) vel += p_.velocity_noise * normal_(rng_);
    if (!std::isfinite(acc) || !std::isfinite(vel)) {
      ++non_finite_samples_;  // never published; reported on diagnostics
      continue;
    }
    sensor_msgs::Imu imu;
    imu.header.stamp = t;
    imu.header.frame_id = p_.frame_prefix + sensors[i].name();
    imu.orientation_covariance[0] = -1.0;       // orientation not provided
    imu.angular_velocity_covariance[0] = -1.0;  // angular velocity not provided
    imu.linear_acceleration.z = acc;
    // x and y are exactly zero in a vertical-plane model; the variance is the noise's (a tiny
    // floor keeps the matrix from reading as "unknown", which all zeros means).
    const double var = std::max(p_.acceleration_noise * p_.acceleration_noise, 1e-12);
    imu.linear_acceleration_covariance = {var, 0, 0, 0, var, 0, 0, 0, var};
    imu_pubs_[i].publish(imu);
    last_sample_stamp_ = t.toSec();
    geometry_msgs::Vector3Stamped v;
    v.header = imu.header;
    v.vector.z = vel;
    velocity_pubs_[i].publish(v);
    ++samples_published_;
  }
}

void SimulatorNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  auto& sim = runner_->simulation();
  const bool finite = sim.displacement().allFinite();
  if (!finite || state_resets_ > 0) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR,
                 "non-finite bridge state: simulation was reset to rest");
  } else if (non_finite_samples_ > 0) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "non-finite samples withheld");
  } else if (resumed_) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                 "resumed after a lost run: " + std::to_string(passages_lost_) +
                     " passage(s) interrupted");
  } else if (p_.real_time_factor > 0.0 && lag_ > 0.1) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "falling behind the wall clock");
  } else if (passages_refused_ > 0) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "passages refused: " + last_refusal_);
  } else {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "running");
  }
  stat.add("simulated time (s)", sim.time());
  {
    // To the microsecond: lets a bag audit see whether the tail of a stream is missing.
    std::ostringstream last;
    last << std::fixed << std::setprecision(6) << last_sample_stamp_;
    stat.add("last sample stamp (s)", last.str());
  }
  stat.add("real-time factor requested", p_.real_time_factor);
  stat.add("real-time factor achieved", rtf_achieved_);
  stat.add("step time mean (us)", step_count_ ? 1e6 * step_time_sum_ / step_count_ : 0.0);
  stat.add("lag behind wall clock (s)", lag_);
  stat.add("max lag (s)", max_lag_);
  stat.add("samples published", samples_published_);
  stat.add("non-finite samples withheld", non_finite_samples_);
  stat.add("state resets", state_resets_);
  stat.add("resumed after a lost run", resumed_ ? "yes" : "no");
  stat.add("passages interrupted by a lost run", passages_lost_);
  stat.add("passages accepted", passages_accepted_);
  stat.add("passages refused", passages_refused_);
  stat.add("passages pending", passages_->pendingCount());
  stat.add("passages active", passages_->activeCount());
  stat.add("DOFs", sim.model().numDofs());
  stat.add("vehicles on the model", static_cast<int>(sim.vehicles().size()));
}

void SimulatorNode::publishClock(const ros::Time& t) {
  rosgraph_msgs::Clock c;
  c.clock = t;
  clock_pub_.publish(c);
}

void SimulatorNode::run() {
  auto& sim = runner_->simulation();
  const double dt = sim.integrator().dt();
  std::string problem;
  std::optional<vbi::SimulatorCheckpoint> lost;
  if (p_.resume) lost = loadCheckpoint(pnh_, kCheckpointKey, problem);
  if (!problem.empty()) ROS_WARN("vbi_simulator: ignoring a malformed checkpoint: %s", problem.c_str());
  origin_ = sim_time_ ? kSimTimeOrigin : ros::Time::now();
  event_listeners_ = sample_listeners_ = p_.min_subscribers;
  if (lost) {
    // A run of this node was lost (killed, crashed): continue its clock with the bridge at rest,
    // wait for the listeners it had, and report its open passages as interrupted.
    origin_.fromSec(lost->origin);
    const double resume = sim_time_ ? vbi::resumeStamp(*lost, ros::WallTime::now().toSec(), samplePeriod())
                                    : ros::Time::now().toSec();
    sim.resetClock(std::max(0.0, resume - lost->origin));
    event_listeners_ = std::max(event_listeners_, lost->event_subscribers);
    sample_listeners_ = std::max(sample_listeners_, lost->sample_subscribers);
    resumed_ = true;
    ROS_WARN("vbi_simulator: resuming after a lost run (its last stamp %.4f s): the bridge is at "
             "rest, time resumes at %.4f s, %zu open passage(s) interrupted",
             lost->last_stamp, stamp(sim.time()).toSec(), lost->open_passages.size());
  }
  passages_->setReportOffset(origin_.toSec());
  run_t0_ = rtf_sim_mark_ = sim.time();
  run_wall0_ = ros::WallTime::now();
  if (lost) {
    // Checkpoint at once: lost again while holding, the next run still resumes forward (the
    // clock does not move while holding) and still reports these passages.
    unreported_ = lost->open_passages;
    writeCheckpoint();
  }
  if (sim_time_) publishClock(stamp(sim.time()));
  publishModalFrequencies();
  // A finite timetable can be handed over before the clock starts, so no passage races a
  // fast simulation: hold at the start until enough passages are accepted (bounded).
  const ros::WallTime hold_until = ros::WallTime::now() + ros::WallDuration(p_.wait_timeout);
  auto listeners_missing = [&]() {
    const auto ne = static_cast<uint32_t>(event_listeners_);
    const auto n = static_cast<uint32_t>(sample_listeners_);
    if (event_pub_.getNumSubscribers() < ne) return true;
    for (size_t i = 0; i < imu_pubs_.size(); ++i) {
      if (imu_pubs_[i].getNumSubscribers() < n || velocity_pubs_[i].getNumSubscribers() < n) {
        return true;
      }
    }
    return false;
  };
  // First the listeners (a recorder must not miss the start); passages wait in their queue.
  while (ros::ok() && listeners_missing() && ros::WallTime::now() < hold_until) {
    if (sim_time_) publishClock(stamp(sim.time()));
    ros::WallDuration(0.02).sleep();
  }
  if (event_listeners_ > 0 || sample_listeners_ > 0) {
    ros::WallDuration(0.5).sleep();  // let the last connections settle
  }
  if (!sim_time_) {
    // On the wall clock a stamp is the acquisition time: time starts now, not before the hold.
    // (No passage has been taken yet: callbacks are not served until the passage hold.)
    if (lost) {
      sim.resetClock(std::max(0.0, (ros::Time::now() - origin_).toSec()));
    } else {
      origin_ = ros::Time::now();
    }
    passages_->setReportOffset(origin_.toSec());
    run_t0_ = rtf_sim_mark_ = sim.time();
  }
  if (lost) {
    std::vector<vbi::PassageEventRecord> interrupted;
    std::ostringstream why;
    why << "the simulator restarted after a lost run (last stamp " << lost->last_stamp
        << " s); the bridge is back at rest and this passage's data is incomplete";
    for (const auto& o : lost->open_passages) {
      interrupted.push_back({o.id, o.train_id, vbi::PassageEventType::kInterrupted, sim.time(), why.str()});
    }
    passages_lost_ = static_cast<long>(interrupted.size());
    publishEvents(interrupted);
    unreported_.clear();
  }
  // A resumed run does not wait for passages: the scheduler sent them to the lost run.
  const long wait_for_passages = lost ? 0 : p_.wait_for_passages;
  while (ros::ok() && passages_accepted_ < wait_for_passages &&
         ros::WallTime::now() < hold_until) {
    if (sim_time_) publishClock(stamp(sim.time()));
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  if (listeners_missing()) {
    ROS_WARN("vbi_simulator: a sensor topic has no subscriber after %.1f s; starting anyway",
             p_.wait_timeout);
  }
  if (passages_accepted_ < wait_for_passages) {
    ROS_WARN("vbi_simulator: %ld of %d passage(s) received within %.1f s; starting anyway",
             passages_accepted_, p_.wait_for_passages, p_.wait_timeout);
  }
  publishSamples();  // the state at t = 0
  const ros::WallTime wall0 = ros::WallTime::now();
  run_wall0_ = wall0;
  holding_ = false;
  writeCheckpoint();
  rtf_wall_mark_ = wall0;
  std::vector<vbi::PassageEventRecord> events;
  while (ros::ok()) {
    ros::spinOnce();
    if (p_.max_duration > 0.0 && sim.time() >= p_.max_duration - 1e-9) break;
    events.clear();
    const auto c0 = std::chrono::steady_clock::now();
    for (int k = 0; k < decimation_; ++k) {
      passages_->beforeStep(events);
      sim.step();
      passages_->afterStep(events);
    }
    step_time_sum_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    step_count_ += decimation_;
    if (!sim.displacement().allFinite() || !sim.velocity().allFinite()) {
      ++state_resets_;
      ROS_ERROR("vbi_simulator: non-finite bridge state at t = %.4f s: resetting to rest",
                sim.time());
      passages_->interruptAll("simulation reset after a non-finite state", events);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sim.displacement().size());
      sim.setBridgeState(zero, zero, zero);
    }
    if (sim_time_) publishClock(stamp(sim.time()));
    publishEvents(events);
    publishSamples();
    if (!events.empty()) checkpoint_dirty_ = true;
    if (checkpoint_dirty_ ||
        (ros::WallTime::now() - checkpoint_wall_).toSec() >= p_.checkpoint_period) {
      writeCheckpoint();
    }
    // Pace: stamps are acquisition times; falling behind delays publication, never drops.
    if (p_.real_time_factor > 0.0) {
      const ros::WallTime target = wall0 + ros::WallDuration((sim.time() - run_t0_) / p_.real_time_factor);
      const ros::WallTime now = ros::WallTime::now();
      if (now < target) {
        (target - now).sleep();
        lag_ = 0.0;
      } else {
        lag_ = (now - target).toSec();
        max_lag_ = std::max(max_lag_, lag_);
      }
    }
    const ros::WallTime now = ros::WallTime::now();
    if ((now - rtf_wall_mark_).toSec() >= 1.0) {
      rtf_achieved_ = (sim.time() - rtf_sim_mark_) / (now - rtf_wall_mark_).toSec();
      rtf_wall_mark_ = now;
      rtf_sim_mark_ = sim.time();
    }
    updater_.update();
  }
  updater_.force_update();
  pnh_.deleteParam(kCheckpointKey);  // a clean stop: nothing to resume
  if (ros::ok() && p_.linger > 0.0) {
    // Stopped by ~max_duration: stay so the messages still in the publishers' queues reach
    // slow subscribers (what a process holds when it exits is lost, and unseen).
    ros::WallDuration(p_.linger).sleep();
  }
  ROS_INFO("vbi_simulator: stopped at t = %.4f s after %ld steps (dt %.6g s)", sim.time(),
           sim.stepCount(), dt);
}

}  // namespace vbi_ros
