# SAC (Haarnoja et al. 2018) on the environment's reward, in the replay loop: twin critics,
# Polyak targets, a tanh-squashed Gaussian actor and a learned temperature (target entropy
# -act_dim). One update per env step after 10000 random ones, batches of 256 from a buffer of the
# last 1M transitions (CleanRL's and rl-baselines3-zoo's MuJoCo settings). With num_envs N every
# vector step takes N updates. The buffer is in every checkpoint (replay/save): a 1M buffer of
# hopper is ~100 MB in memory and ~200 MB on disk.
algorithm: sac
num_steps: 1000            # vector steps per iteration (a progress line, CSV row and stats message each)
replay:
  size: 1000000
  learning_starts: 10000
  batch_size: 256
  updates_per_step: 1
  save: true
sac:
  hidden: [256, 256]
  activation: relu
  actor_learning_rate: 3.0e-4
  critic_learning_rate: 1.0e-3
  alpha_learning_rate: 1.0e-3
  tau: 0.005
  init_alpha: 1.0
  learn_alpha: true
