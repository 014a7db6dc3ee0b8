# The paper's experiments (Zhang, Luo & Yu 2022) on our eight tasks; docs/RESULTS.md.
#   rosrun gail_vr study config/studies/paper.yaml --jobs 2          (about 8 hours on 2 cores)
# Every algorithm runs with the same shipped hyperparameters; demonstrations are the first
# `demos` episodes of data/demos/<task>.bag, every 20th pair. The main table has every adversarial
# algorithm that learns inverted_pendulum (mgail does not: docs/RESULTS.md, study `field`).
tasks: [hopper, half_cheetah, walker2d, ant, swimmer, reacher, inverted_pendulum, inverted_double_pendulum]
algorithms: [bc, gail, gail_gp, wgail, airl, gail_vr]
seeds: {hopper: [1, 2, 3, 4, 5], half_cheetah: [1, 2, 3, 4, 5], walker2d: [1, 2, 3, 4, 5], default: [1, 2, 3]}
demos: 4
variants:
  main: {}
  # Few data (paper Fig. 4; 4 episodes is the main table), 3 seeds per task.
  demos_1: {demos: 1, tasks: [hopper, half_cheetah, walker2d, reacher], algorithms: [gail, gail_vr], seeds: [1, 2, 3]}
  demos_10: {demos: 10, tasks: [hopper, half_cheetah, walker2d, reacher], algorithms: [gail, gail_vr], seeds: [1, 2, 3]}
  # Long training (paper Table 2): late drop over 3x the budget.
  long: {budget: 3, tasks: [hopper, reacher], algorithms: [gail, gail_vr]}
  # The lambda sweep, both forms of the regularizer (paper: BCE - lambda f; per_step: (1 - gamma)^2 f).
  lam0.01_paper: {params: {vr_lambda: 0.01, vr_scale: paper}, tasks: [hopper, half_cheetah], algorithms: [gail_vr], seeds: [1, 2, 3]}
  lam0.1_paper: {params: {vr_lambda: 0.1, vr_scale: paper}, tasks: [hopper, half_cheetah], algorithms: [gail_vr], seeds: [1, 2, 3]}
  lam0.43_paper: {params: {vr_lambda: 0.43, vr_scale: paper}, tasks: [hopper, half_cheetah], algorithms: [gail_vr], seeds: [1, 2, 3]}
  lam0.01_per_step: {params: {vr_lambda: 0.01, vr_scale: per_step}, tasks: [hopper, half_cheetah], algorithms: [gail_vr], seeds: [1, 2, 3]}
  lam0.1_per_step: {params: {vr_lambda: 0.1, vr_scale: per_step}, tasks: [hopper, half_cheetah], algorithms: [gail_vr], seeds: [1, 2, 3]}
  lam0.43_per_step: {params: {vr_lambda: 0.43, vr_scale: per_step}, tasks: [hopper, half_cheetah], algorithms: [gail_vr], seeds: [1, 2, 3]}
