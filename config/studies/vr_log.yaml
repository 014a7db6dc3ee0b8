# Issue 10: the bounded form of the regularizer, BCE - lambda * log f (vr_scale: log), at the
# paper's lambda grid, on hopper and reacher (the vr_probe tasks), half_cheetah (GAIL's discriminator
# saturates: D-loss below 0.01 on 2 of 5 seeds) and inverted_double_pendulum, where GAIL's reward
# collapses after reaching the expert (docs/RESULTS.md).
#   rosrun gail_vr study config/studies/vr_log.yaml --jobs 2
tasks: [hopper, reacher, half_cheetah, inverted_double_pendulum]
algorithms: [gail_vr]
seeds: [1, 2]
demos: 4
variants:
  log_0.01: {params: {vr_scale: log, vr_lambda: 0.01}, tasks: [hopper, reacher, half_cheetah]}
  log_0.1: {params: {vr_scale: log, vr_lambda: 0.1}}
  log_0.43: {params: {vr_scale: log, vr_lambda: 0.43}}
