# Issue 10's ant failure: every adversarial run's policy noise falls to log-std -2.7 to -3.3 per
# action (entropy -10 to -15) before it walks. The floor that fixed inverted_double_pendulum
# (study idp_log_std) on the main table's ant runs, seed 1.
#   rosrun gail_vr study config/studies/ant_log_std.yaml --jobs 2
tasks: [ant]
algorithms: [gail, gail_vr]
seeds: [1]
demos: 4
variants:
  floor-1: {params: {ppo: {min_log_std: -1.0}}}
