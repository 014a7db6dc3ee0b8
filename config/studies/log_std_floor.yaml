# Issue 10: does the log-std floor that removed inverted_double_pendulum's collapse (study
# idp_log_std) cost or help elsewhere? gail and gail_vr with ppo.min_log_std -2 on the main
# table's tasks and seeds but ant (ant: study ant_log_std).
#   rosrun gail_vr study config/studies/log_std_floor.yaml --jobs 2
tasks: [hopper, half_cheetah, walker2d, swimmer, reacher, inverted_pendulum, inverted_double_pendulum]
algorithms: [gail, gail_vr]
seeds: [1, 2, 3]
demos: 4
variants:
  floor-2: {params: {ppo: {min_log_std: -2.0}}}
