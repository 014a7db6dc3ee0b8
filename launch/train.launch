<launch>
  <!-- A training session: simulator + demonstrations + trainer.
         roslaunch gail_vr train.launch task:=hopper algo:=gail_vr seed:=1
       Watch it:  plot:=true opens live curves (rosrun gail_vr live_plot), rviz:=true shows env 0,
                  rostopic echo /trainer/d_loss, rostopic echo /trainer/stats.
       Afterwards: $(arg output_dir) holds checkpoint.ck, progress.csv, *.png and result.txt. -->
  <!-- roslaunch's ros-args listing of these arguments calls those with an empty default "required":
       they are optional. -->
  <arg name="task" default="hopper" doc="MuJoCo task (config/tasks/TASK.yaml), or urdf with urdf:="/>
  <arg name="algo" default="gail_vr" doc="gail_vr | gail | gail_gp | wgail | mgail | mgail_replay | airl | dagger | bc | ppo | sac | td3 | dac"/>
  <arg name="seed" default="0" doc="seed of the trainer, the simulator and the demonstrations' selection"/>
  <arg name="demos" default="$(find gail_vr)/data/demos/$(arg task).bag" doc="the demonstration bag (file and live modes)"/>
  <!-- Where the demonstrations come from:
         file:     demo_node reads $(arg demos);
         live:     `rosbag play` of $(arg demos) feeds a live demo_node (replay.launch), so the session
                   trains on what arrives over /expert/transition (num_trajectories must be > 0);
         external: no demo_node here; the trainer asks $(arg demo_service), e.g. a demo_node of
                   yours fed by a live source or your own rosbag play. -->
  <arg name="demo_mode" default="file" doc="file | live | external: where the demonstrations come from"/>
  <arg name="demo_format" default="native" doc="native | joint_state (a robot's /joint_states + /expert/action bag)"/>
  <arg name="demo_service" default="/demo/get_demonstrations" doc="external: the demonstration service to ask"/>
  <arg name="play_rate" default="1" doc="live: rosbag play's rate factor"/>
  <arg name="pair_tolerance" default="0.001" doc="joint_state: [s] between a state and its command (live: arrival times)"/>
  <arg name="num_trajectories" default="0" doc="episodes of the bag to train on (0: every one)"/>
  <arg name="subsample" default="20" doc="every k-th pair of each episode is kept"/>
  <arg name="num_envs" default="8" doc="environments"/>
  <arg name="num_threads" default="2" doc="the simulator's stepping threads"/>
  <!-- env_groups > 1 pipelines the rollout: the simulator steps one group of envs while the trainer
       computes the next group's actions. It pays when the simulator has a core to spare (one stepping
       thread, another host); with num_threads filling every core, 1 is faster (docs/BENCHMARKS.md). -->
  <arg name="env_groups" default="1" doc="envs stepped in this many groups in turn (pipelining)"/>
  <arg name="output_dir" default="$(env HOME)/gail_vr_runs/$(arg task)_$(arg algo)_$(arg seed)" doc="where checkpoint.ck, progress.csv, plots and result.txt go"/>
  <arg name="total_env_steps" default="" doc="(optional) env steps of the run (empty: the task file's; on resume, the checkpoint's)"/>
  <arg name="sim_mode" default="ros" doc="ros: a sim_node; in_process: MuJoCo inside the trainer"/>
  <arg name="resume" default="false" doc="continue from output_dir/checkpoint.ck"/>
  <!-- output_dir holds one run: a new session there is refused unless resume:=true continues it or
       overwrite:=true moves its files aside (to output_dir/replaced_<k>/). -->
  <arg name="overwrite" default="false" doc="move an earlier run's files in output_dir aside"/>
  <arg name="rviz" default="false" doc="show env 0 in rviz"/>
  <arg name="plot" default="false" doc="a live_plot window of the training's statistics"/>
  <!-- A YAML file of trainer parameters loaded after the task's and the algorithm's files, so that
       it overrides them (e.g. vr_lambda: 0.01, vr_scale: paper); the study runner writes one per run. -->
  <arg name="params" default="" doc="(optional) a YAML of trainer parameters loaded last (it overrides the task's and the algorithm's)"/>
  <!-- Your own robot (docs/OWN_ROBOT.md): task:=urdf urdf:=robot.urdf, and a YAML of simulator
       parameters (default_effort, actuators, max_episode_steps, frame_skip) for the sim_node. -->
  <arg name="urdf" default="" doc="(optional) task:=urdf: the robot's URDF file"/>
  <arg name="sim_params" default="" doc="(optional) task:=urdf: a YAML of simulator parameters for the sim_node"/>
  <!-- dagger's expert: a policy_node serving $(arg expert) on /expert/get_actions, or with
       expert_node:=false, that checkpoint run inside the trainer (no service calls). -->
  <arg name="expert" default="$(find gail_vr)/data/experts/$(arg task).ck" doc="dagger: the expert checkpoint"/>
  <arg name="expert_node" default="true" doc="dagger: serve the expert from a policy_node (false: run it in the trainer)"/>
  <!-- The file arguments as the nodes read them: a relative path from the directory roslaunch was
       started in ($PWD; the nodes themselves run in ~/.ros), ~/ from $HOME. An empty one becomes
       that directory: every use of an optional one is guarded by the argument's own test. -->
  <arg name="demos_path" value="$(eval optenv('HOME', '') + demos[1:] if demos[:2] == '~/' else demos if demos[:1] == '/' else optenv('PWD', '.') + '/' + demos)"/>
  <arg name="output_dir_path" value="$(eval optenv('HOME', '') + output_dir[1:] if output_dir[:2] == '~/' else output_dir if output_dir[:1] == '/' else optenv('PWD', '.') + '/' + output_dir)"/>
  <arg name="params_path" value="$(eval optenv('HOME', '') + params[1:] if params[:2] == '~/' else params if params[:1] == '/' else optenv('PWD', '.') + '/' + params)"/>
  <arg name="urdf_path" value="$(eval optenv('HOME', '') + urdf[1:] if urdf[:2] == '~/' else urdf if urdf[:1] == '/' else optenv('PWD', '.') + '/' + urdf)"/>
  <arg name="sim_params_path" value="$(eval optenv('HOME', '') + sim_params[1:] if sim_params[:2] == '~/' else sim_params if sim_params[:1] == '/' else optenv('PWD', '.') + '/' + sim_params)"/>
  <arg name="expert_path" value="$(eval optenv('HOME', '') + expert[1:] if expert[:2] == '~/' else expert if expert[:1] == '/' else optenv('PWD', '.') + '/' + expert)"/>

  <node if="$(eval sim_mode == 'ros')" pkg="gail_vr" type="sim_node" name="sim" output="log" required="true">
    <param name="task" value="$(arg task)"/>
    <param name="num_envs" value="$(arg num_envs)"/>
    <param name="num_threads" value="$(arg num_threads)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="visualize" value="$(arg rviz)"/>
    <param name="visualize_every" value="4"/>
    <param if="$(eval urdf != '')" name="model" value="$(arg urdf_path)"/>
    <rosparam if="$(eval sim_params != '')" command="load" file="$(arg sim_params_path)"/>
  </node>

  <!-- ppo, sac and td3 learn from the environment's reward: no demonstrations. -->
  <node if="$(eval algo not in ('ppo', 'sac', 'td3') and demo_mode == 'file')" pkg="gail_vr" type="demo_node" name="demo" output="screen">
    <param name="bags" value="$(arg demos_path)"/>
    <param name="format" value="$(arg demo_format)"/>
    <param name="pair_tolerance" value="$(arg pair_tolerance)"/>
    <param name="task" value="$(arg task)"/>
    <param name="num_trajectories" value="$(arg num_trajectories)"/>
    <param name="subsample" value="$(arg subsample)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <include if="$(eval algo not in ('ppo', 'sac', 'td3') and demo_mode == 'live')" file="$(find gail_vr)/launch/replay.launch">
    <arg name="bag" value="$(arg demos_path)"/>
    <arg name="format" value="$(arg demo_format)"/>
    <arg name="task" value="$(arg task)"/>
    <arg name="num_trajectories" value="$(arg num_trajectories)"/>
    <arg name="subsample" value="$(arg subsample)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rate" value="$(arg play_rate)"/>
    <arg name="pair_tolerance" value="$(arg pair_tolerance)"/>
  </include>

  <node if="$(eval algo == 'dagger' and expert_node)" pkg="gail_vr" type="policy_node" name="expert" output="screen" required="true">
    <param name="policy" value="$(arg expert_path)"/>
    <param name="serve" value="true"/>
  </node>

  <node pkg="gail_vr" type="trainer_node" name="trainer" output="screen" required="true">
    <rosparam command="load" file="$(find gail_vr)/config/tasks/$(arg task).yaml"/>
    <rosparam command="load" file="$(find gail_vr)/config/algorithms/$(arg algo).yaml"/>
    <rosparam if="$(eval params != '')" command="load" file="$(arg params_path)"/>
    <param if="$(eval total_env_steps != '')" name="total_env_steps" value="$(arg total_env_steps)"/>
    <param if="$(eval total_env_steps == '')" name="resume_keeps_budget" value="true"/>
    <param name="task" value="$(arg task)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="sim_mode" value="$(arg sim_mode)"/>
    <param name="num_envs" value="$(arg num_envs)"/>
    <param name="num_threads" value="$(arg num_threads)"/>
    <param name="env_groups" value="$(arg env_groups)"/>
    <param name="output_dir" value="$(arg output_dir_path)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="overwrite" value="$(arg overwrite)"/>
    <param name="demo_service" value="$(arg demo_service)"/>
    <!-- in_process, your own robot's model and simulator settings go to the trainer's MuJoCo -->
    <param if="$(eval urdf != '' and sim_mode == 'in_process')" name="model" value="$(arg urdf_path)"/>
    <rosparam if="$(eval sim_params != '' and sim_mode == 'in_process')" command="load" file="$(arg sim_params_path)"/>
    <param if="$(eval algo == 'dagger' and not expert_node)" name="expert_policy" value="$(arg expert_path)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find gail_vr)/config/rviz/sim.rviz"/>
  <node if="$(arg plot)" pkg="gail_vr" type="live_plot" name="live_plot">
    <param name="trainer" value="/trainer"/>
  </node>
</launch>
