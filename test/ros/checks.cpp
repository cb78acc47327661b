// Test nodes of the rostest suite (test/ros/*.test select them with --gtest_filter).
#include <geometry_msgs/Vector3Stamped.h>
#include <sensor_msgs/Imu.h>
#include <gtest/gtest.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "vbi_monitor/ModalComparison.h"
#include "vbi_monitor/ModalFrequencies.h"
#include "vbi_monitor/PassageEvent.h"
#include "vbi_monitor/TrainPassage.h"

namespace {

// The package's executables sit next to this test program, in the devel space and in the install
// space alike (the rostests are installed with them).
std::string packageExe(const std::string& name) {
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n <= 0) return name;
  const std::string path(self, static_cast<std::size_t>(n));
  return path.substr(0, path.rfind('/') + 1) + name;
}
#define VBI_SIMULATE_EXE packageExe("vbi_simulate")
#define VBI_SIMULATOR_EXE packageExe("vbi_simulator")
#define VBI_SCHEDULER_EXE packageExe("vbi_train_scheduler")
#define VBI_RECORDER_EXE packageExe("vbi_recorder")

template <class M>
typename M::ConstPtr waitFor(const std::string& topic, double wall_timeout) {
  typename M::ConstPtr got;
  ros::NodeHandle nh;
  ros::Subscriber s = nh.subscribe<M>(topic, 10, [&](const typename M::ConstPtr& m) {
    if (!got) got = m;
  });
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_timeout);
  while (ros::ok() && !got && ros::WallTime::now() < end) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  return got;
}

double privateDouble(const std::string& key, double fallback) {
  double v = fallback;
  ros::NodeHandle("~").getParam(key, v);
  return v;
}

std::string privateString(const std::string& key, const std::string& fallback = "") {
  std::string v = fallback;
  ros::NodeHandle("~").getParam(key, v);
  return v;
}

// 1. Scheduler -> simulator -> analysis in sim time: the first frequency matches the model.
TEST(EndToEnd, IdentifiedFirstFrequencyMatchesTheModel) {
  const auto c = waitFor<vbi_monitor::ModalComparison>("/bridge/analysis/modal_comparison",
                                                       privateDouble("timeout", 120.0));
  ASSERT_TRUE(c) << "no modal comparison published";
  ASSERT_FALSE(c->identified_frequencies.empty());
  EXPECT_TRUE(c->within_tolerance) << c->verdict;
  // The dominant peak is the first vertical mode (of a span): one of the lowest model modes.
  EXPECT_LT(c->model_indices[0], privateDouble("lowest_modes", 1.0)) << c->verdict;
  EXPECT_LT(std::abs(c->relative_errors[0]), c->tolerance) << c->verdict;
  EXPECT_NEAR(c->window_end.toSec() - c->window_start.toSec(), privateDouble("window", 10.0), 1e-6);
  // Keep the record (if any) running long enough to take this message too.
  ros::WallDuration(1.0).sleep();
}

// 3. The simulator's midspan velocity equals vbi_simulate's for the same scenario.
TEST(CliEquivalence, PublishedVelocityEqualsTheCommandLineOutput) {
  std::map<long, double> published;  // key: time in microseconds of simulated time
  ros::NodeHandle nh;
  const double origin = 1.0;  // the simulator's sim-time origin
  ros::Subscriber s = nh.subscribe<geometry_msgs::Vector3Stamped>(
      "/bridge/sensors/midspan/velocity", 100000,
      [&](const geometry_msgs::Vector3Stamped::ConstPtr& m) {
        published[std::lround((m->header.stamp.toSec() - origin) * 1e6)] = m->vector.z;
      });
  // The simulator holds its clock until someone listens to its events, too.
  int events_seen = 0;  // (counts imu samples and events: only their subscriptions matter)
  ros::Subscriber imu = nh.subscribe<sensor_msgs::Imu>(
      "/bridge/sensors/midspan/imu", 100000, [&](const sensor_msgs::Imu::ConstPtr&) { ++events_seen; });
  ros::Subscriber events = nh.subscribe<vbi_monitor::PassageEvent>(
      "/bridge/passage_events", 10,
      [&](const vbi_monitor::PassageEvent::ConstPtr&) { ++events_seen; });
  const double duration = privateDouble("duration", 0.8);
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(60.0);
  while (ros::ok() && ros::WallTime::now() < end &&
         (published.empty() || published.rbegin()->first < std::lround(duration * 1e6))) {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  ASSERT_FALSE(published.empty());
  const std::string csv = privateString("csv", "/tmp/vbi_cli_equivalence.csv");
  const std::string cmd = std::string(VBI_SIMULATE_EXE) + " " + privateString("scenario") +
                          " --quiet --output " + csv + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line.rfind("t,midspan.displacement,midspan.velocity", 0), 0u) << line;
  int compared = 0;
  double max_diff = 0.0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string t, d, v;
    std::getline(ss, t, ',');
    std::getline(ss, d, ',');
    std::getline(ss, v, ',');
    auto it = published.find(std::lround(std::stod(t) * 1e6));
    if (it == published.end()) continue;
    max_diff = std::max(max_diff, std::abs(it->second - std::stod(v)));
    ++compared;
  }
  // Same core, same steps: identical to the last bit (CSV keeps 17 significant digits).
  EXPECT_GE(compared, static_cast<int>(duration * 1000) - 1);
  EXPECT_EQ(max_diff, 0.0);
}

// 4. A recorded bag replayed into the analysis node alone gives the live comparison again.
TEST(BagReplay, ReplayedAnalysisEqualsTheRecordedOne) {
  const std::string bag_path = privateString("bag");
  rosbag::Bag bag;
  ASSERT_NO_THROW(bag.open(bag_path, rosbag::bagmode::Read)) << bag_path;
  vbi_monitor::ModalComparison::ConstPtr recorded;
  rosbag::View view(bag, rosbag::TopicQuery(std::string("/bridge/analysis/modal_comparison")));
  for (const auto& m : view) {
    if (auto c = m.instantiate<vbi_monitor::ModalComparison>()) recorded = c;
  }
  ASSERT_TRUE(recorded) << "the bag holds no modal comparison";
  // Nothing lost on the way into the bag: one sample per period from the first to the last.
  rosbag::View samples(bag, rosbag::TopicQuery(std::string("/bridge/sensors/midspan/velocity")));
  double first = -1.0, last = -1.0, max_gap = 0.0;
  long count = 0;
  for (const auto& m : samples) {
    const double t = m.instantiate<geometry_msgs::Vector3Stamped>()->header.stamp.toSec();
    if (first < 0.0) first = t;
    if (last >= 0.0) max_gap = std::max(max_gap, t - last);
    last = t;
    ++count;
  }
  const double rate = privateDouble("sensor_rate", 200.0);
  EXPECT_EQ(count, std::lround((last - first) * rate) + 1) << "samples missing from the bag";
  EXPECT_NEAR(max_gap, 1.0 / rate, 1e-6);
  EXPECT_NEAR(first, 1.0, 1e-9);  // from the simulator's first sample on
  const auto replayed = waitFor<vbi_monitor::ModalComparison>("/replay/analysis/modal_comparison",
                                                              privateDouble("timeout", 120.0));
  ASSERT_TRUE(replayed);
  EXPECT_EQ(replayed->passage_id, recorded->passage_id);
  EXPECT_EQ(replayed->window_start, recorded->window_start);
  ASSERT_EQ(replayed->identified_frequencies.size(), recorded->identified_frequencies.size());
  for (size_t i = 0; i < recorded->identified_frequencies.size(); ++i) {
    EXPECT_DOUBLE_EQ(replayed->identified_frequencies[i], recorded->identified_frequencies[i]);
  }
  EXPECT_EQ(replayed->within_tolerance, recorded->within_tolerance);
}

// 5a. A missing or invalid scenario: the simulator exits with a clear error.
struct Exit {
  int code;
  std::string output;
};
Exit runNode(const std::string& exe, const std::string& name, const std::string& args) {
  const std::string cmd = exe + " __name:=" + name + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (p && fgets(buf, sizeof(buf), p)) out += buf;
  const int status = p ? pclose(p) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

Exit runSimulator(const std::string& args) { return runNode(VBI_SIMULATOR_EXE, "bad_simulator", args); }

// Bad parameters of every node: exit code 2 and a message naming the parameter; a malformed
// restart checkpoint is reported and ignored (the node starts afresh).
TEST(BadInput, BadParametersStopEachNodeWithTheParameterNamed) {
  // Each case under its own node name: "_key:=value" arguments stay on the parameter server.
  Exit e = runNode(VBI_SIMULATOR_EXE, "bad_simulator_rtf",
                   "_scenario:=" + privateString("scenario") + " _real_time_factor:=5");
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("real_time_factor = 5 needs /use_sim_time true"), std::string::npos)
      << e.output;
  e = runNode(VBI_RECORDER_EXE, "bad_recorder", "_bag:=/nonexistent/folder/x.bag _regex:=.*");
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("folder '/nonexistent/folder' does not exist or is not writable"),
            std::string::npos) << e.output;
  e = runNode(VBI_RECORDER_EXE, "bad_recorder", "_bag:=/tmp/vbi_bad.bag '_regex:=(sensors'");
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("is not a regular expression"), std::string::npos) << e.output;
  {
    // The recorder replaces nothing unasked, and never a non-regular file; a relative path lands
    // in ROS_HOME; with no publisher it says so instead of writing an empty bag in silence.
    const char* ros_home = std::getenv("ROS_HOME");
    ASSERT_NE(ros_home, nullptr);
    const std::string dir = std::string(ros_home) + "/recorder_check_" + std::to_string(getpid());
    ASSERT_EQ(std::system(("rm -rf " + dir + " && mkdir -p " + dir + " && echo old > " + dir +
                           "/old.bag && mkfifo " + dir + "/fifo.bag").c_str()), 0);
    e = runNode(VBI_RECORDER_EXE, "bad_recorder_exists", "_bag:=" + dir + "/old.bag _regex:=.*");
    EXPECT_EQ(e.code, 2) << e.output;
    EXPECT_NE(e.output.find("old.bag' exists (set /bad_recorder_exists/overwrite true to replace it)"),
              std::string::npos) << e.output;
    e = runNode(VBI_RECORDER_EXE, "bad_recorder_fifo",
                "_bag:=" + dir + "/fifo.bag _regex:=.* _overwrite:=true");
    EXPECT_EQ(e.code, 2) << e.output;
    EXPECT_NE(e.output.find("exists and is not a regular file (never replaced)"), std::string::npos)
        << e.output;
    e = runNode(VBI_RECORDER_EXE, "bad_recorder_relative", "_bag:=no_such_folder/x.bag _regex:=.*");
    EXPECT_EQ(e.code, 2) << e.output;
    EXPECT_NE(e.output.find("folder '" + std::string(ros_home) + "/no_such_folder'"), std::string::npos)
        << e.output;
    e = runNode("timeout -s INT 4 " + std::string(VBI_RECORDER_EXE), "recorder_no_publisher",
                "_bag:=" + dir + "/empty.bag _regex:=/nobody_publishes_this _publisher_timeout:=0.5");
    EXPECT_NE(e.output.find("no publisher on the 0 recorded topic(s)"), std::string::npos) << e.output;
    struct stat st {};  // the FIFO is still there (not replaced)
    EXPECT_EQ(::lstat((dir + "/fifo.bag").c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    std::system(("rm -rf " + dir).c_str());
  }
  e = runNode(VBI_SIMULATOR_EXE, "bad_simulator_nan_int",
              "_scenario:=" + privateString("scenario") + " _min_subscribers:=nan");
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("min_subscribers must be an integer (got nan): accepted [0, 1000]"),
            std::string::npos) << e.output;
  e = runNode(VBI_SCHEDULER_EXE, "bad_scheduler_lead",
              "_train_library:=" + privateString("train_library") + " _timetable:=" +
                  privateString("timetable") + " _lead_time:=1e12");
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("/bad_scheduler_lead/lead_time = 1e+12 is out of range"), std::string::npos)
      << e.output;
  e = runNode(VBI_SCHEDULER_EXE, "bad_scheduler",
              "_train_library:=" + privateString("train_library") + " _random:=true");
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("/bad_scheduler/random must be a dictionary"), std::string::npos) << e.output;
  ros::param::set("/bad_simulator_ckpt/checkpoint", std::string("garbage"));
  e = runNode(VBI_SIMULATOR_EXE, "bad_simulator_ckpt",
              "_scenario:=" + privateString("scenario") + " _max_duration:=0.05 _linger:=0");
  EXPECT_EQ(e.code, 0) << e.output;
  EXPECT_NE(e.output.find("ignoring a malformed checkpoint: parameter /bad_simulator_ckpt/checkpoint"),
            std::string::npos) << e.output;
  EXPECT_FALSE(ros::param::has("/bad_simulator_ckpt/checkpoint"));  // a clean stop removes it
}

TEST(BadInput, MissingOrInvalidScenarioStopsTheSimulatorWithAClearError) {
  Exit e = runSimulator("_scenario:=/nonexistent/bridge.yaml");
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("/bad_simulator/scenario = '/nonexistent/bridge.yaml' is not a readable file"),
            std::string::npos)
      << e.output;
  const std::string bad = "/tmp/vbi_bad_scenario_" + std::to_string(getpid()) + ".yaml";
  {
    std::ifstream src(privateString("scenario"));
    std::ofstream dst(bad);
    std::string l;
    while (std::getline(src, l)) {
      const auto p = l.find("E: 2.87e9");
      if (p != std::string::npos) l.replace(p, 9, "E: -2.87e9");
      dst << l << "\n";
    }
  }
  e = runSimulator("_scenario:=" + bad);
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("structure.lines[0].E: value -2870000000 is out of range"),
            std::string::npos)
      << e.output;
  e = runSimulator("_scenario:=" + privateString("scenario") + " _sensor_rate:=300");
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("sensor_rate = 300 Hz must divide"), std::string::npos) << e.output;
  std::remove(bad.c_str());
}

// 5c. Passages the simulator cannot accept are refused with a reason; it goes on running.
TEST(BadInput, UnacceptablePassagesAreRefusedAndTheSimulationGoesOn) {
  ros::NodeHandle nh;
  auto pub = nh.advertise<vbi_monitor::TrainPassage>("/probe_sim/passages", 10);
  std::vector<vbi_monitor::PassageEvent> events;
  ros::Subscriber sub = nh.subscribe<vbi_monitor::PassageEvent>(
      "/probe_sim/passage_events", 10,
      [&](const vbi_monitor::PassageEvent::ConstPtr& e) { events.push_back(*e); });
  int samples = 0;
  ros::Subscriber vel = nh.subscribe<geometry_msgs::Vector3Stamped>(
      "/probe_sim/sensors/midspan/velocity", 1000,
      [&](const geometry_msgs::Vector3Stamped::ConstPtr&) { ++samples; });
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(15.0);
  while (ros::ok() && (pub.getNumSubscribers() == 0 || samples == 0) &&
         ros::WallTime::now() < until) {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_GT(pub.getNumSubscribers(), 0u);
  auto passage = [&](std::uint32_t id, double speed, const std::string& type, int vehicles = 1,
                     double entry_in = 5.0) {
    vbi_monitor::TrainPassage p;
    p.passage_id = id;
    p.train_id = "probe";
    p.speed = speed;
    p.entry_time = ros::Time::now() + ros::Duration(entry_in);
    vbi_monitor::VehicleDescription v;
    v.type = type;
    v.mass = 1000.0;
    for (int k = 0; k < vehicles; ++k) p.vehicles.push_back(v);
    pub.publish(p);
  };
  passage(1, -10.0, "moving_mass");
  passage(2, std::nan(""), "moving_mass");
  passage(3, 20.0, "hovercraft");
  passage(4, 20.0, "moving_mass");  // a good one, after the bad ones
  passage(5, 1e300, "moving_mass");  // huge
  passage(6, 20.0, "moving_mass", 0);  // empty vehicle array
  passage(7, 20.0, "moving_mass");  // another good one
  // id 4 again: a duplicate
  passage(4, 20.0, "moving_mass");
  // ros::Time cannot be negative: "past" is ros::Time(1) on the wall clock.
  vbi_monitor::TrainPassage late;
  late.passage_id = 8;
  late.speed = 20.0;
  late.entry_time = ros::Time(1.0);
  late.vehicles.resize(1);
  late.vehicles[0].type = "moving_mass";
  late.vehicles[0].mass = 1000.0;
  pub.publish(late);
  const size_t n_sent = 9;
  const ros::WallTime wait = ros::WallTime::now() + ros::WallDuration(10.0);
  while (ros::ok() && events.size() < n_sent && ros::WallTime::now() < wait) {
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  ASSERT_EQ(events.size(), n_sent);
  using E = vbi_monitor::PassageEvent;
  EXPECT_EQ(events[0].event, E::REFUSED);
  EXPECT_NE(events[0].detail.find("speed -10 m/s out of range"), std::string::npos) << events[0].detail;
  EXPECT_EQ(events[1].event, E::REFUSED);
  EXPECT_NE(events[1].detail.find("speed"), std::string::npos) << events[1].detail;
  EXPECT_EQ(events[2].event, E::REFUSED);
  EXPECT_NE(events[2].detail.find("'hovercraft'"), std::string::npos) << events[2].detail;
  EXPECT_EQ(events[3].event, E::SCHEDULED) << events[3].detail;
  EXPECT_EQ(events[4].event, E::REFUSED);
  EXPECT_NE(events[4].detail.find("speed 1e+300 m/s out of range"), std::string::npos) << events[4].detail;
  EXPECT_EQ(events[5].event, E::REFUSED);
  EXPECT_NE(events[5].detail.find("no vehicles"), std::string::npos) << events[5].detail;
  EXPECT_EQ(events[6].event, E::SCHEDULED) << events[6].detail;
  EXPECT_EQ(events[7].event, E::REFUSED);
  EXPECT_NE(events[7].detail.find("passage id 4 was already received"), std::string::npos) << events[7].detail;
  EXPECT_EQ(events[8].event, E::REFUSED);
  EXPECT_NE(events[8].detail.find("too late"), std::string::npos) << events[8].detail;
  const int before = samples;
  ros::WallDuration(0.5).sleep();
  ros::spinOnce();
  EXPECT_GT(samples, before);  // still running
  // ... and its diagnostics say so: refusals counted, pace and step time reported.
  std::map<std::string, std::string> values;
  int level = -1;
  ros::Subscriber diag = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& a) {
        for (const auto& st : a->status) {
          if (st.name.find("probe_sim/simulator") == std::string::npos) continue;
          level = st.level;
          for (const auto& kv : st.values) values[kv.key] = kv.value;
        }
      });
  const ros::WallTime diag_wait = ros::WallTime::now() + ros::WallDuration(5.0);
  while (ros::ok() && values["passages refused"] != "3" && ros::WallTime::now() < diag_wait) {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  EXPECT_EQ(values["passages refused"], "7");
  EXPECT_EQ(values["passages accepted"], "2");
  EXPECT_EQ(level, diagnostic_msgs::DiagnosticStatus::WARN);  // refusals are a warning
  EXPECT_GT(std::stod(values.count("real-time factor achieved") ? values["real-time factor achieved"] : "0"), 0.5);
  EXPECT_TRUE(values.count("step time mean (us)"));
  EXPECT_TRUE(values.count("lag behind wall clock (s)"));
  EXPECT_EQ(values["non-finite samples withheld"], "0");
}

// 5c. Every passage the scheduler publishes is accounted for: the simulator's answer (accepted or
// refused), or counted lost when none comes; never more than ~max_unanswered in flight.
TEST(BadInput, EveryPublishedPassageIsAnsweredOrCountedLost) {
  ros::NodeHandle nh;
  std::vector<std::uint32_t> ids;
  ros::Publisher answers = nh.advertise<vbi_monitor::PassageEvent>("/probe_sched/passage_events", 100);
  ros::Subscriber passages = nh.subscribe<vbi_monitor::TrainPassage>(
      "/probe_sched/passages", 1000, [&](const vbi_monitor::TrainPassage::ConstPtr& m) {
        ids.push_back(m->passage_id);
      });
  std::map<std::string, std::string> values;
  ros::Subscriber diag = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& a) {
        for (const auto& st : a->status)
          if (st.name.find("probe_sched/scheduler") != std::string::npos)
            for (const auto& kv : st.values) values[kv.key] = kv.value;
      });
  auto spinFor = [&](double seconds, const std::function<bool()>& done) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && !done() && ros::WallTime::now() < end) {
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
  };
  while (answers.getNumSubscribers() == 0) spinFor(0.1, [] { return false; });
  spinFor(0.5, [&] { return ids.size() >= 5; });  // the first five, before any is answered
  spinFor(0.3, [] { return false; });
  ASSERT_EQ(ids.size(), 5u) << "published beyond ~max_unanswered before any answer";
  for (int k = 0; k < 3; ++k) {  // accept two, refuse one: room for three more
    vbi_monitor::PassageEvent e;
    e.passage_id = ids[k];
    e.event = k < 2 ? vbi_monitor::PassageEvent::SCHEDULED : vbi_monitor::PassageEvent::REFUSED;
    e.detail = "test answer";
    answers.publish(e);
  }
  spinFor(0.5, [&] { return ids.size() >= 8; });
  EXPECT_EQ(ids.size(), 8u);
  // The rest go out as the unanswered ones expire (1 s each round): all 20 in about 4 s.
  spinFor(15.0, [&] { return ids.size() >= 20 && values["passages awaiting an answer"] == "0"; });
  EXPECT_EQ(ids.size(), 20u);
  EXPECT_EQ(values["passages published"], "20");
  EXPECT_EQ(values["passages accepted by the simulator"], "2");
  EXPECT_EQ(values["passages refused by the simulator"], "1");
  EXPECT_EQ(values["passages lost: no answer within answer_timeout"], "17");
  EXPECT_EQ(values["passages awaiting an answer"], "0");
}

// 5b. NaN samples into the analysis node are counted and reported; the next window is analysed.
TEST(BadInput, NanSamplesAreCountedAndTheNextWindowIsStillAnalysed) {
  ros::NodeHandle nh;
  auto vel = nh.advertise<geometry_msgs::Vector3Stamped>("/probe/sensors/midspan/velocity", 10000);
  auto events = nh.advertise<vbi_monitor::PassageEvent>("/probe/passage_events", 10, true);
  auto modal = nh.advertise<vbi_monitor::ModalFrequencies>("/probe/modal_frequencies", 1, true);
  std::vector<vbi_monitor::ModalComparison> results;
  ros::Subscriber sub = nh.subscribe<vbi_monitor::ModalComparison>(
      "/probe/analysis/modal_comparison", 10,
      [&](const vbi_monitor::ModalComparison::ConstPtr& m) { results.push_back(*m); });
  long nan_reported = -1;
  ros::Subscriber diag = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& a) {
        for (const auto& s : a->status) {
          if (s.name.find("probe/analysis") == std::string::npos) continue;
          for (const auto& kv : s.values) {
            if (kv.key == "samples rejected: non-finite") nan_reported = std::stol(kv.value);
          }
        }
      });
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(10.0);
  while (ros::ok() && vel.getNumSubscribers() == 0 && ros::WallTime::now() < until) {
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_GT(vel.getNumSubscribers(), 0u);
  vbi_monitor::ModalFrequencies mf;
  mf.frequencies = {3.0, 9.0};
  mf.descriptions = {"first", "second"};
  modal.publish(mf);
  ros::WallDuration(0.3).sleep();
  const double fs = 100.0, f = 3.0, zeta = 0.01;
  int nan_sent = 0, backwards_sent = 0, duplicates_sent = 0, foreign_sent = 0;
  // Passage 1: NaN and Inf samples, stamps going back and repeated (rejected and counted);
  // passage 2: clean; passage 3: one huge value (1e300) in its window.
  for (int passage = 1; passage <= 3; ++passage) {
    const double t_left = 10.0 * passage;
    vbi_monitor::PassageEvent ev;
    ev.header.stamp = ros::Time(t_left);
    ev.passage_id = passage;
    ev.event = vbi_monitor::PassageEvent::LEFT;
    events.publish(ev);
    ros::WallDuration(0.2).sleep();
    for (int i = 0; i < 700; ++i) {
      geometry_msgs::Vector3Stamped m;
      const double t = t_left + i / fs;
      m.header.stamp = ros::Time(t);
      const double tau = t - t_left;
      m.vector.z = std::exp(-zeta * 2 * M_PI * f * tau) * std::sin(2 * M_PI * f * tau);
      if (passage == 1 && i % 97 == 13) {
        m.vector.z = (i % 2) ? std::nan("") : INFINITY;  // bad samples in the first window
        ++nan_sent;
      }
      if (passage == 3 && i == 300) m.vector.z = 1e300;
      vel.publish(m);
      if (passage == 2 && i % 100 == 50) {
        geometry_msgs::Vector3Stamped other = m;  // another sensor's sample on this topic
        other.header.frame_id = "bridge_b/midspan";
        other.header.stamp = ros::Time(t + 0.5 / fs);
        other.vector.z = 5.0;  // would wreck the window if it were mixed in
        vel.publish(other);
        ++foreign_sent;
      }
      if (passage == 1 && i % 151 == 7) {
        geometry_msgs::Vector3Stamped back = m;  // an older stamp after a newer one
        back.header.stamp = ros::Time(t - 0.5);
        vel.publish(back);
        ++backwards_sent;
        vel.publish(m);  // the same stamp again
        ++duplicates_sent;
      }
      if (i % 50 == 0) ros::WallDuration(0.01).sleep();
    }
    const ros::WallTime wait = ros::WallTime::now() + ros::WallDuration(10.0);
    while (ros::ok() && results.size() < static_cast<size_t>(passage) && ros::WallTime::now() < wait) {
      ros::spinOnce();
      ros::WallDuration(0.02).sleep();
    }
  }
  ASSERT_EQ(results.size(), 3u);
  for (int k = 0; k < 2; ++k) {
    const auto& r = results[k];
    EXPECT_FALSE(r.discarded) << r.verdict;
    ASSERT_FALSE(r.identified_frequencies.empty());
    EXPECT_NEAR(r.identified_frequencies[0], 3.0, 0.01) << r.verdict;
    EXPECT_TRUE(r.within_tolerance) << r.verdict;
  }
  EXPECT_EQ(results[1].passage_id, 2u);
  // The huge value is rejected as implausible (~max_abs_value), its one-sample gap bridged,
  // and the window analysed as if it had not come.
  const auto& huge = results[2];
  EXPECT_EQ(huge.passage_id, 3u);
  EXPECT_FALSE(huge.discarded) << huge.verdict;
  ASSERT_FALSE(huge.identified_frequencies.empty()) << huge.verdict;
  EXPECT_NEAR(huge.identified_frequencies[0], 3.0, 0.01) << huge.verdict;
  EXPECT_TRUE(huge.within_tolerance) << huge.verdict;
  long backwards_reported = -1, duplicates_reported = -1, huge_reported = -1, foreign_reported = -1;
  ros::Subscriber diag2 = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& a) {
        for (const auto& s : a->status) {
          if (s.name.find("probe/analysis") == std::string::npos) continue;
          for (const auto& kv : s.values) {
            if (kv.key == "samples rejected: stamp backwards") backwards_reported = std::stol(kv.value);
            if (kv.key == "samples rejected: duplicate stamp") duplicates_reported = std::stol(kv.value);
            if (kv.key == "samples rejected: beyond max_abs_value") huge_reported = std::stol(kv.value);
            if (kv.key == "samples rejected: foreign frame_id") foreign_reported = std::stol(kv.value);
          }
        }
      });
  const ros::WallTime wait = ros::WallTime::now() + ros::WallDuration(5.0);
  while (ros::ok() && (nan_reported < nan_sent || backwards_reported < backwards_sent) &&
         ros::WallTime::now() < wait) {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  EXPECT_EQ(nan_reported, nan_sent);
  EXPECT_EQ(backwards_reported, backwards_sent);
  EXPECT_EQ(duplicates_reported, duplicates_sent);
  EXPECT_EQ(huge_reported, 1);
  EXPECT_EQ(foreign_reported, foreign_sent);  // refused, and the second window still passed
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "vbi_rostest_checks");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
