<launch>
  <!-- Records a policy's demonstrations through ROS: a simulator node (1 env), policy_node
       driving it in lock-step, and `rosbag record` of the stream. The bag is a native
       demonstration bag (gail_vr/demo/bag_format.h); the launch ends when the episodes are done.
         roslaunch gail_vr record_demos.launch task:=hopper episodes:=10 output:=/tmp/hopper.bag
         rosrun gail_vr inspect_demonstrations /tmp/hopper.bag
       Same seed, same data as `record_demonstrations` (in-process) and `evaluate_policy`. -->
  <arg name="task" default="hopper"/>
  <arg name="policy" default="$(find gail_vr)/data/experts/$(arg task).ck"/>
  <arg name="episodes" default="10"/>
  <arg name="output" default="$(env HOME)/$(arg task)_expert.bag"/>  <!-- absolute: rosbag record runs in ~/.ros -->
  <arg name="seed" default="1000"/>             <!-- reset noise (the simulator's) and action sampling -->
  <arg name="stochastic" default="false"/>      <!-- true: sample actions instead of the mean -->
  <arg name="max_episode_steps" default="0"/>   <!-- 0: the task's own limit -->
  <arg name="rate" default="500"/>              <!-- [Hz] env steps per wall second; 0: as fast as possible.
       rosbag record drops messages (queue of 100) when it falls behind a burst: the bag reader then
       reports a step gap. 500 Hz is safe on a loaded 2-core machine. -->
  <arg name="sim_name" default="record_sim"/>   <!-- not "sim": leaves a training session's simulator alone -->
  <!-- The file arguments as the nodes read them: a relative path from the directory roslaunch was
       started in ($PWD; the nodes themselves run in ~/.ros), ~/ from $HOME. An empty one becomes
       that directory: every use of an optional one is guarded by the argument's own test. -->
  <arg name="policy_path" value="$(eval optenv('HOME', '') + policy[1:] if policy[:2] == '~/' else policy if policy[:1] == '/' else optenv('PWD', '.') + '/' + policy)"/>
  <arg name="output_path" value="$(eval optenv('HOME', '') + output[1:] if output[:2] == '~/' else output if output[:1] == '/' else optenv('PWD', '.') + '/' + output)"/>

  <node pkg="gail_vr" type="sim_node" name="$(arg sim_name)" output="log" required="true">
    <param name="task" value="$(arg task)"/>
    <param name="num_envs" value="1"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="max_episode_steps" value="$(arg max_episode_steps)"/>
    <param name="visualize" value="false"/>
  </node>

  <node pkg="gail_vr" type="policy_node" name="policy" output="screen" required="true">
    <param name="policy" value="$(arg policy_path)"/>
    <param name="sim_namespace" value="/$(arg sim_name)"/>
    <param name="task" value="$(arg task)"/>
    <param name="episodes" value="$(arg episodes)"/>
    <param name="stochastic" value="$(arg stochastic)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="wait_for_subscribers" value="1"/>  <!-- rosbag record: not a step before it listens -->
    <param name="start_delay" value="1.0"/>         <!-- its spinner starts after it connects -->
    <param name="max_rate" value="$(arg rate)"/>
    <param name="linger" value="1.0"/>
  </node>

  <node pkg="rosbag" type="record" name="record" output="log"
        args="--lz4 -O $(arg output_path) /expert/transition /expert/info"/>
</launch>
