<?xml version="1.0"?>
<package format="3">
  <name>vbi_monitor</name>
  <version>0.1.0</version>
  <description>
    Vehicle-bridge interaction (VBI) simulation and vibration monitoring of railway bridges:
    a ROS-free finite-element core (Euler-Bernoulli beams, Yang-Wu VBI element, Newmark/HHT-alpha,
    CHOLMOD, eigen-analysis), a command-line simulator, and ROS 1 nodes that publish virtual
    sensor streams, schedule train passages and identify modal frequencies from free decay.
  </description>
  <maintainer email="dev@example.com">vbi_monitor developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>rosbag</depend>
  <depend>topic_tools</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>rostest</test_depend>
  <!-- the scripts: rosrun, rosparam (load_test.sh), rosnode (install-space test) -->
  <exec_depend>rosbash</exec_depend>
  <exec_depend>rosparam</exec_depend>
  <test_depend>rosnode</test_depend>

  <!-- Eigen is in the core's public headers (catkin_package DEPENDS EIGEN3) -->
  <depend>eigen</depend>
  <depend>suitesparse</depend>
  <depend>yaml-cpp</depend>
  <!-- Spectra (header-only, used inside the core's .cpp files) has no rosdep key: Debian's
       libspectra-dev, installed by scripts/install_deps.sh (README "Dependencies") -->

  <!-- plot_results.py and its vbi_plots package -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>benchmark</test_depend>
</package>
