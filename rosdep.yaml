# A rosdep source for Debian 12 (bookworm), whose archive packages ROS 1 itself: every key that
# package.xml names, mapped to the Debian packages that provide it (scripts/setup.sh installs
# exactly these, and test/python/test_rosdep.py checks that the three agree). To let rosdep resolve
# gail_vr's keys on Debian 12:
#   echo "yaml file://$(rospack find gail_vr)/rosdep.yaml" > /etc/ros/rosdep/sources.list.d/30-gail_vr.list
#   rosdep update && rosdep install --from-paths $(rospack find gail_vr) --ignore-src
# The keys are upstream rosdep's names where it has the dependency (ROS packages by their package
# name, python3-numpy, ...); mujoco, slurm and gnu-parallel are this file's own.
catkin: {debian: {bookworm: [catkin, python3-catkin-pkg]}}
message_generation: {debian: {bookworm: [ros-message-generation]}}
message_runtime: {debian: {bookworm: [ros-message-runtime]}}
roscpp: {debian: {bookworm: [libroscpp-dev, python3-roscpp-msg, ros-core-dev]}}
rosbag: {debian: {bookworm: [librosbag-dev, python3-rosbag]}}
roslib: {debian: {bookworm: [libroslib-dev]}}
rospy: {debian: {bookworm: [python3-rospy]}}
rosgraph: {debian: {bookworm: [python3-rosgraph]}}
roslaunch: {debian: {bookworm: [python3-roslaunch, python3-rosmaster]}}
rosbash: {debian: {bookworm: [rosbash]}}
rostopic: {debian: {bookworm: [python3-rostopic]}}
rosservice: {debian: {bookworm: [python3-rosservice]}}
rosnode: {debian: {bookworm: [python3-rosnode]}}
std_msgs: {debian: {bookworm: [libstd-msgs-dev, python3-std-msgs]}}
std_srvs: {debian: {bookworm: [libstd-srvs-dev, python3-std-srvs]}}
sensor_msgs: {debian: {bookworm: [libsensor-msgs-dev, python3-sensor-msgs]}}
geometry_msgs: {debian: {bookworm: [libgeometry-msgs-dev, python3-geometry-msgs]}}
visualization_msgs: {debian: {bookworm: [libvisualization-msgs-dev, python3-visualization-msgs]}}
diagnostic_msgs: {debian: {bookworm: [libdiagnostic-msgs-dev, python3-diagnostic-msgs]}}
rosgraph_msgs: {debian: {bookworm: [libros-rosgraph-msgs-dev, python3-rosgraph-msgs]}}
tf2: {debian: {bookworm: [libtf2-dev]}}
tf2_ros: {debian: {bookworm: [libtf2-ros-dev, libtf2-msgs-dev, python3-tf2-msgs]}}
rviz: {debian: {bookworm: [rviz]}}
eigen: {debian: {bookworm: [libeigen3-dev]}}
urdfdom: {debian: {bookworm: [liburdfdom-dev, liburdfdom-headers-dev]}}
mujoco: {debian: {bookworm: [libmujoco-dev, libqhull-dev]}}
python3-numpy: {debian: {bookworm: [python3-numpy]}}
python3-matplotlib: {debian: {bookworm: [python3-matplotlib, python3-tk]}}
python3-yaml: {debian: {bookworm: [python3-yaml]}}
python3-setuptools: {debian: {bookworm: [python3-setuptools]}}
gnuplot: {debian: {bookworm: [gnuplot-nox]}}
rostest: {debian: {bookworm: [librostest-dev, python3-rostest]}}
gtest: {debian: {bookworm: [googletest, libgtest-dev]}}
python3-pytest: {debian: {bookworm: [python3-pytest]}}
python3-onnx: {debian: {bookworm: [python3-onnx]}}
python3-opencv: {debian: {bookworm: [python3-opencv]}}
xvfb: {debian: {bookworm: [xvfb, x11-apps]}}
slurm: {debian: {bookworm: [slurmctld, slurmd, slurm-client, munge]}}
gnu-parallel: {debian: {bookworm: [parallel]}}
