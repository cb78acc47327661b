<!-- The paper's section 3.1 case, monitored: one passage of the sprung mass, 10 s of free decay,
     then the analysis compares the identified frequency with the eigen-analysis and the launch
     ends by itself. roslaunch vbi_monitor paper_sprung_mass.launch [record:=true bag:=PATH] [rviz:=true] -->
<launch>
  <arg name="record" default="false" doc="record a bag with vbi_recorder (every lost message counted)"/>
  <arg name="overwrite" default="false" doc="replace an existing bag at the path"/>
  <arg name="bag" default="paper_sprung_mass.bag" doc="bag path (relative: in ROS_HOME)"/>
  <arg name="real_time_factor" default="10" doc="simulated s per wall s (sim time; 0: as fast as possible)"/>
  <arg name="ns" default="bridge" doc="namespace of this bridge (topics, node names, frame ids)"/>
  <arg name="include_gravity" default="true" doc="REP-145: the Imu reports specific force, gravity included (+g on z at rest); false: the motion alone"/>
  <arg name="rviz" default="false" doc="start RViz showing the bridge, the train and the sensors"/>
  <include file="$(find vbi_monitor)/launch/monitoring.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="include_gravity" value="$(arg include_gravity)"/>
    <arg name="scenario" value="$(find vbi_monitor)/config/scenarios/paper_sprung_mass.yaml"/>
    <arg name="timetable" value="$(find vbi_monitor)/config/timetables/paper_sprung_mass.yaml"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="sensor_rate" value="200"/>
    <arg name="lowpass_hz" value="30"/>
    <arg name="wait_for_passages" value="1"/>
    <arg name="lead_time" value="60"/>
    <arg name="exit_after" value="1"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="overwrite" value="$(arg overwrite)"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rviz_config" value="$(find vbi_monitor)/config/rviz/bridge.rviz"/>
  </include>
</launch>
