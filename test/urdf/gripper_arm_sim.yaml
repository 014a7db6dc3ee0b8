# sim_node parameters for gripper_arm.urdf (sim.launch / train.launch sim_params:=...).
default_effort: 4          # [N m] the elbow has no effort limit in the URDF
max_episode_steps: 200     # 2 s at dt 0.01 s (frame_skip 5 x MuJoCo's 2 ms)
