<?xml version="1.0"?>
<package format="3">
  <name>gail_vr</name>
  <version>0.1.0</version>
  <description>
    Generative adversarial imitation learning with a variance-regularized discriminator (GAIL-VR),
    with the GAIL, WGAIL, GAIL-GP and BC baselines, on MuJoCo tasks behind ROS.
  </description>
  <maintainer email="developers@gail-vr.org">gail_vr developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rviz</exec_depend>  <!-- rviz:=true in the launch files -->
  <!-- The Python tools (study, live_plot, compare_bags) and the run plots (plot_run.sh). -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>gnuplot</exec_depend>

  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>roslib</depend>
  <depend>rosgraph_msgs</depend>
  <depend>eigen</depend>
  <depend>urdfdom</depend>
  <!-- MuJoCo 2.2 comes from Debian's libmujoco-dev (no rosdep key). -->

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <!-- test_export_policy.py checks the ONNX export with onnx's checker and runs it in OpenCV's DNN module. -->
  <test_depend>python3-onnx</test_depend>
  <test_depend>python3-opencv</test_depend>
  <!-- The rviz rostest also needs Debian's xvfb and x11-apps (xwd); scripts/setup.sh installs them. -->
</package>
