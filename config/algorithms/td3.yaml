# TD3 (Fujimoto et al. 2018) on the environment's reward, in the replay loop: twin critics,
# target-policy smoothing (noise 0.2 clipped at 0.5), an actor update and Polyak targets every
# second update, exploration noise 0.1 (in [-1, 1] units of the action range). One update per env
# step after 10000 random ones, batches of 256 from a buffer of the last 1M transitions.
algorithm: td3
num_steps: 1000            # vector steps per iteration
replay:
  size: 1000000
  learning_starts: 10000
  batch_size: 256
  updates_per_step: 1
  save: true
td3:
  hidden: [256, 256]
  activation: relu
  actor_learning_rate: 3.0e-4
  critic_learning_rate: 3.0e-4
  tau: 0.005
  policy_noise: 0.2
  noise_clip: 0.5
  policy_delay: 2
  exploration_noise: 0.1
