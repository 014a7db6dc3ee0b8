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

  <!-- Every key resolves on Debian 12 through rosdep.yaml beside this file (test/python/test_rosdep.py). -->
  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>  <!-- catkin_python_setup -->

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rviz</exec_depend>  <!-- rviz:=true in the launch files -->
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rosbash</exec_depend>     <!-- rosrun -->
  <exec_depend>rostopic</exec_depend>    <!-- the README's commands -->
  <exec_depend>rosservice</exec_depend>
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
  <depend>mujoco</depend>  <!-- MuJoCo 2.2: Debian's libmujoco-dev (a key of rosdep.yaml) -->

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rosnode</test_depend>
  <!-- test_export_policy.py checks the ONNX export with onnx's checker and runs it in OpenCV's DNN module. -->
  <test_depend>python3-onnx</test_depend>
  <test_depend>python3-opencv</test_depend>
  <test_depend>xvfb</test_depend>          <!-- the rviz rostest: a virtual display and xwd -->
  <test_depend>slurm</test_depend>         <!-- test_scheduler.py: a one-node Slurm with munge -->
  <test_depend>gnu-parallel</test_depend>
</package>
