<launch>
  <!-- A trained policy on a robot (controller_node, include/gail_vr/ros/controller_ros.h): the
       robot's sensor_msgs/JointState in, effort commands out at a fixed rate, zero effort until
       enabled (rosservice call /controller/enable "data: true"), a watchdog, /diagnostics.
         roslaunch gail_vr controller.launch policy:=run/checkpoint.ck model:=robot.urdf -->
  <arg name="policy"/>                                  <!-- a checkpoint trained with task:=urdf -->
  <arg name="model"/>                                   <!-- the robot's URDF, as in training -->
  <arg name="default_effort" default="0"/>              <!-- as in training, for joints without an effort limit -->
  <arg name="state_topic" default="/joint_states"/>
  <arg name="command_topic" default="/joint_group_effort_controller/command"/>
  <arg name="command_format" default="float64_multi_array"/>  <!-- or joint_state -->
  <arg name="rate" default="0"/>                        <!-- [Hz] 0: 1 / dt, the rate of training -->
  <arg name="state_timeout" default="0"/>               <!-- [s] the watchdog; 0: 3 x dt -->
  <arg name="on_timeout" default="zero"/>               <!-- or hold -->
  <arg name="start_enabled" default="false"/>
  <!-- File arguments as the node reads them: a relative path from $PWD, ~/ from $HOME. -->
  <arg name="policy_path" value="$(eval optenv('HOME', '') + policy[1:] if policy[:2] == '~/' else policy if policy[:1] == '/' else optenv('PWD', '.') + '/' + policy)"/>
  <arg name="model_path" value="$(eval optenv('HOME', '') + model[1:] if model[:2] == '~/' else model if model[:1] == '/' else optenv('PWD', '.') + '/' + model)"/>

  <node pkg="gail_vr" type="controller_node" name="controller" output="screen" required="true">
    <param name="policy" value="$(arg policy_path)"/>
    <param name="model" value="$(arg model_path)"/>
    <param name="default_effort" value="$(arg default_effort)"/>
    <param name="state_topic" value="$(arg state_topic)"/>
    <param name="command_topic" value="$(arg command_topic)"/>
    <param name="command_format" value="$(arg command_format)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="state_timeout" value="$(arg state_timeout)"/>
    <param name="on_timeout" value="$(arg on_timeout)"/>
    <param name="start_enabled" value="$(arg start_enabled)"/>
  </node>
</launch>
