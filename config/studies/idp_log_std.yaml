# Issue 10's inverted_double_pendulum collapse: every adversarial run passes 0.9, then the policy's
# noise has shrunk to sigma ~0.007 (log-std -4.9) and it falls and never recovers. The
# demonstrations are mean actions, so a discriminator can always tell the policy's noise apart:
# does a floor on PPO's log-std (ppo.min_log_std) keep the exploration it needs to recover?
#   rosrun gail_vr study config/studies/idp_log_std.yaml --jobs 1
tasks: [inverted_double_pendulum]
algorithms: [gail, gail_gp, wgail, gail_vr]
seeds: [1, 2, 3]
demos: 4
variants:
  floor-1: {params: {ppo: {min_log_std: -1.0}}, algorithms: [gail]}
  floor-2: {params: {ppo: {min_log_std: -2.0}}}
