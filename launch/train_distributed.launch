<launch>
  <!-- A training session over several simulator nodes: num_sims sim_nodes in the namespaces
       /sim_0, /sim_1, ... (num_envs environments each), a demonstration node and a trainer that
       steps all simulators concurrently in lock-step (trainer ~sim_namespaces; it trains on
       num_sims x num_envs environments).
         roslaunch gail_vr train_distributed.launch task:=hopper algo:=gail_vr num_sims:=2 num_envs:=8
       Topics, outputs and the other arguments are those of train.launch; num_sims is 1 to 4 here
       (add a sim_<k> block below for more).

       Several machines. roslaunch starts every node over ssh on the machine named by its
       machine="..." attribute; each host needs this package built at the same path and an
       env-loader script that sources the workspace (e.g. build/.ws/devel/env.sh), and
       ROS_MASTER_URI / ROS_IP must let the hosts reach each other. Uncomment and adapt:

       <machine name="hostA" address="192.168.1.10" user="ros" env-loader="/home/ros/gail_vr/build/.ws/devel/env.sh"/>
       <machine name="hostB" address="192.168.1.11" user="ros" env-loader="/home/ros/gail_vr/build/.ws/devel/env.sh"/>

       and add machine="hostA" to <node name="sim_0" ...>, machine="hostB" to <node name="sim_1" ...>
       (the trainer and the demo node stay on the machine running roslaunch unless given one too).
       The commented-out attributes below show where. A simulator node's num_threads should match
       its host's cores (on one machine: one node per core, num_threads 1).

       The trainer pipelines the rollout in env_groups groups (default 2: with two simulators,
       one each), so a node steps its group while the trainer computes another group's actions:
       the round trip hides behind the physics (docs/BENCHMARKS.md). -->
  <arg name="task" default="hopper"/>
  <arg name="algo" default="gail_vr"/>          <!-- gail_vr | gail | gail_gp | wgail | mgail | mgail_replay | airl | dagger | bc | ppo | sac | td3 | dac -->
  <arg name="seed" default="0"/>                <!-- trainer seed; simulator k gets seed + 1000 k -->
  <arg name="demos" default="$(find gail_vr)/data/demos/$(arg task).bag"/>
  <arg name="num_trajectories" default="0"/>   <!-- 0: every episode of the bag -->
  <arg name="subsample" default="20"/>
  <arg name="num_sims" default="2"/>            <!-- simulator nodes /sim_0 .. /sim_{num_sims-1}, 1 to 4 -->
  <arg name="num_envs" default="8"/>            <!-- environments per simulator node -->
  <arg name="num_threads" default="1"/>         <!-- stepping threads per simulator node -->
  <arg name="env_groups" default="2"/>        <!-- pipelined rollout groups; 1: none (docs/BENCHMARKS.md) -->
  <arg name="output_dir" default="$(env HOME)/gail_vr_runs/$(arg task)_$(arg algo)_$(arg seed)_dist"/>
  <arg name="total_env_steps" default=""/>      <!-- empty: the task's config/tasks/<task>.yaml value -->
  <arg name="resume" default="false"/>
  <arg name="overwrite" default="false"/>     <!-- move an earlier run in output_dir aside (else refused) -->
  <arg name="step_timeout" default="10"/>       <!-- [s] a simulator silent for longer stops the session -->
  <arg name="params" default=""/>               <!-- a YAML file of trainer parameters loaded last (overrides) -->
  <arg name="required" default="true"/>         <!-- false: the other nodes outlive the trainer (rostest) -->
  <arg name="rviz" default="false"/>            <!-- shows env 0 of /sim_0 -->
  <!-- The file arguments as the nodes read them: a relative path from the directory roslaunch was
       started in ($PWD; the nodes themselves run in ~/.ros), ~/ from $HOME. An empty one becomes
       that directory: every use of an optional one is guarded by the argument's own test. -->
  <arg name="demos_path" value="$(eval optenv('HOME', '') + demos[1:] if demos[:2] == '~/' else demos if demos[:1] == '/' else optenv('PWD', '.') + '/' + demos)"/>
  <arg name="output_dir_path" value="$(eval optenv('HOME', '') + output_dir[1:] if output_dir[:2] == '~/' else output_dir if output_dir[:1] == '/' else optenv('PWD', '.') + '/' + output_dir)"/>
  <arg name="params_path" value="$(eval optenv('HOME', '') + params[1:] if params[:2] == '~/' else params if params[:1] == '/' else optenv('PWD', '.') + '/' + params)"/>

  <node pkg="gail_vr" type="sim_node" name="sim_0" output="log" required="$(arg required)">
        <!-- machine="hostA" -->
    <param name="task" value="$(arg task)"/>
    <param name="num_envs" value="$(arg num_envs)"/>
    <param name="num_threads" value="$(arg num_threads)"/>
    <param name="seed" value="$(eval int(arg('seed')) + 0)"/>
    <param name="visualize" value="$(arg rviz)"/>
    <param name="visualize_every" value="4"/>
  </node>
  <node if="$(eval int(arg('num_sims')) > 1)" pkg="gail_vr" type="sim_node" name="sim_1" output="log"
        required="$(arg required)">
        <!-- machine="hostB" -->
    <param name="task" value="$(arg task)"/>
    <param name="num_envs" value="$(arg num_envs)"/>
    <param name="num_threads" value="$(arg num_threads)"/>
    <param name="seed" value="$(eval int(arg('seed')) + 1000)"/>
    <param name="visualize" value="false"/>     <!-- one /joint_states and tf source: sim_0 -->
  </node>
  <node if="$(eval int(arg('num_sims')) > 2)" pkg="gail_vr" type="sim_node" name="sim_2" output="log"
        required="$(arg required)">
    <param name="task" value="$(arg task)"/>
    <param name="num_envs" value="$(arg num_envs)"/>
    <param name="num_threads" value="$(arg num_threads)"/>
    <param name="seed" value="$(eval int(arg('seed')) + 2000)"/>
    <param name="visualize" value="false"/>
  </node>
  <node if="$(eval int(arg('num_sims')) > 3)" pkg="gail_vr" type="sim_node" name="sim_3" output="log"
        required="$(arg required)">
    <param name="task" value="$(arg task)"/>
    <param name="num_envs" value="$(arg num_envs)"/>
    <param name="num_threads" value="$(arg num_threads)"/>
    <param name="seed" value="$(eval int(arg('seed')) + 3000)"/>
    <param name="visualize" value="false"/>
  </node>

  <node if="$(eval algo not in ('ppo', 'sac', 'td3'))" pkg="gail_vr" type="demo_node" name="demo" output="screen">
    <param name="bags" value="$(arg demos_path)"/>
    <param name="task" value="$(arg task)"/>
    <param name="num_trajectories" value="$(arg num_trajectories)"/>
    <param name="subsample" value="$(arg subsample)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>

  <!-- dagger's expert, as in train.launch: the shipped policy served on /expert/get_actions. -->
  <node if="$(eval algo == 'dagger')" pkg="gail_vr" type="policy_node" name="expert" output="screen" required="$(arg required)">
    <param name="policy" value="$(find gail_vr)/data/experts/$(arg task).ck"/>
    <param name="serve" value="true"/>
  </node>

  <node pkg="gail_vr" type="trainer_node" name="trainer" output="screen" required="$(arg required)">
    <rosparam command="load" file="$(find gail_vr)/config/tasks/$(arg task).yaml"/>
    <rosparam command="load" file="$(find gail_vr)/config/algorithms/$(arg algo).yaml"/>
    <param if="$(eval total_env_steps != '')" name="total_env_steps" value="$(arg total_env_steps)"/>
    <param name="task" value="$(arg task)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="sim_mode" value="ros"/>
    <!-- ['/sim_0', '/sim_1', ...] -->
    <rosparam param="sim_namespaces" subst_value="true">$(eval str(['/sim_%d' % k for k in range(int(arg('num_sims')))]))</rosparam>
    <param name="step_timeout" value="$(arg step_timeout)"/>
    <param name="env_groups" value="$(arg env_groups)"/>
    <param name="output_dir" value="$(arg output_dir_path)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="overwrite" value="$(arg overwrite)"/>
    <rosparam if="$(eval params != '')" command="load" file="$(arg params_path)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find gail_vr)/config/rviz/sim.rviz"/>
</launch>
