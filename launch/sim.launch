<launch>
  <!-- One simulator node (/sim): N MuJoCo environments behind ~action / ~step / ~reset /
       ~get_task_info, env 0 shown in rviz through tf and /sim/markers.
         roslaunch gail_vr sim.launch task:=walker2d num_envs:=16 rviz:=true
       With command_topic, a robot instead (task urdf): one env stepped in real time with the
       efforts on that topic, its joint states on /joint_states (include/gail_vr/ros/sim_robot_ros.h).
         roslaunch gail_vr sim.launch task:=urdf model:=robot.urdf command_topic:=/joint_group_effort_controller/command -->
  <arg name="task" default="hopper"/>
  <arg name="num_envs" default="1"/>
  <arg name="seed" default="0"/>
  <arg name="model" default=""/>              <!-- MJCF/URDF overriding the task's own; a URDF with task:=urdf -->
  <arg name="max_episode_steps" default="0"/> <!-- 0: the task's own limit -->
  <arg name="num_threads" default="1"/>
  <arg name="visualize" default="true"/>
  <arg name="visualize_every" default="1"/>
  <arg name="publish_clock" default="false"/> <!-- true: /clock from the simulation, /use_sim_time for everyone -->
  <arg name="rviz" default="false"/>
  <arg name="command_topic" default=""/>       <!-- robot mode: std_msgs/Float64MultiArray efforts -->
  <arg name="real_time_factor" default="1"/>   <!-- robot mode: simulated seconds per wall second -->
  <arg name="sim_params" default=""/>         <!-- a YAML of further sim_node parameters (urdf: default_effort, actuators) -->
  <!-- The file arguments as the nodes read them: a relative path from the directory roslaunch was
       started in ($PWD; the nodes themselves run in ~/.ros), ~/ from $HOME. An empty one becomes
       that directory: every use of an optional one is guarded by the argument's own test. -->
  <arg name="model_path" value="$(eval optenv('HOME', '') + model[1:] if model[:2] == '~/' else model if model[:1] == '/' else optenv('PWD', '.') + '/' + model)"/>
  <arg name="sim_params_path" value="$(eval optenv('HOME', '') + sim_params[1:] if sim_params[:2] == '~/' else sim_params if sim_params[:1] == '/' else optenv('PWD', '.') + '/' + sim_params)"/>

  <param name="/use_sim_time" value="$(arg publish_clock)"/>

  <node pkg="gail_vr" type="sim_node" name="sim" output="screen" required="true">
    <param name="task" value="$(arg task)"/>
    <param if="$(eval model != '')" name="model" value="$(arg model_path)"/>
    <param name="num_envs" value="$(arg num_envs)"/>
    <param name="seed" value="$(arg seed)"/>
    <param if="$(eval str(max_episode_steps) != '0')" name="max_episode_steps" value="$(arg max_episode_steps)"/>
    <param name="num_threads" value="$(arg num_threads)"/>
    <param name="visualize" value="$(arg visualize)"/>
    <param name="visualize_every" value="$(arg visualize_every)"/>
    <param name="publish_clock" value="$(arg publish_clock)"/>
    <param if="$(eval command_topic != '')" name="command_topic" value="$(arg command_topic)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <rosparam if="$(eval sim_params != '')" command="load" file="$(arg sim_params_path)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find gail_vr)/config/rviz/sim.rviz"/>
</launch>
