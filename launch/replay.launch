<launch>
  <!-- Feeds a demonstration bag to demo_node live: demo_node (~live) listens on
       /expert/transition while `rosbag play` replays the bag, and serves the same validated
       dataset as file mode (~get_demonstrations is pending until num_trajectories episodes came).
         roslaunch gail_vr replay.launch bag:=$(rospack find gail_vr)/data/demos/hopper.bag num_trajectories:=3
         rosservice call /demo/get_demonstrations -->
  <arg name="bag"/>
  <arg name="format" default="native"/>         <!-- native | joint_state (a robot's /joint_states + /expert/action) -->
  <arg name="task" default="hopper"/>
  <arg name="num_trajectories" default="10"/>
  <arg name="subsample" default="1"/>
  <arg name="seed" default="0"/>
  <arg name="task_info_service" default=""/>   <!-- e.g. /sim/get_task_info: dimensions from a simulator -->
  <arg name="rate" default="1"/>               <!-- rosbag play's rate factor -->
  <!-- joint_state: a state and its command are paired by arrival time within this [s]; keep it
       below half the time between steps at this rate (dt / rate), and above the transport's jitter -->
  <arg name="pair_tolerance" default="0.001"/>
  <arg name="delay" default="1"/>              <!-- [s] after advertising -->
  <arg name="demo_name" default="demo"/>

  <node pkg="gail_vr" type="demo_node" name="$(arg demo_name)" output="screen">
    <param name="live" value="true"/>
    <param name="format" value="$(arg format)"/>
    <param name="pair_tolerance" value="$(arg pair_tolerance)"/>
    <param name="task" value="$(arg task)"/>
    <param name="num_trajectories" value="$(arg num_trajectories)"/>
    <param name="subsample" value="$(arg subsample)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="task_info_service" value="$(arg task_info_service)"/>
  </node>

  <!-- Only the data topics (demo_node live does not read the info), not before demo_node listens,
       and with a deep outgoing queue: rosbag play's default of 100 drops the oldest messages when
       the connection stalls for a moment (seen at start-up), and a subscriber that connects late
       misses the first steps; demo_node rejects either as a step numbering gap. The bag is made
       absolute here (rosbag play runs in ~/.ros): a relative one from $PWD, ~/ from $HOME. -->
  <arg name="play_topics" value="$(eval '/expert/transition' if format == 'native' else '/joint_states /expert/action')"/>
  <node pkg="rosbag" type="play" name="play" output="log"
        args="$(eval '--wait-for-subscribers --queue=100000 --delay %s --rate %s %s --topics %s' % (delay, rate, optenv('HOME', '') + bag[1:] if bag[:2] == '~/' else bag if bag[:1] == '/' else optenv('PWD', '.') + '/' + bag, play_topics))"/>
</launch>
