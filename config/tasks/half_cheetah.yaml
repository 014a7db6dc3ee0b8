# Per-task training settings for half_cheetah (PPO part; the algorithm's file adds the discriminator).
total_env_steps: 2000000
num_steps: 256            # per env per iteration: 8 envs x 256 = 2048 samples
gamma: 0.99
gae_lambda: 0.95
policy_hidden: [64, 64]
value_hidden: [64, 64]
policy:
  learning_rate: 3.0e-4
value:
  learning_rate: 3.0e-4
anneal_learning_rate: true
ppo:
  epochs: 10
  minibatches: 32
  clip: 0.2
  value_coef: 0.5
  entropy_coef: 0.0
  max_grad_norm: 0.5
  min_log_std: -2.0      # floor on the policy's log-std: without it the noise collapses (docs/RESULTS.md, log_std_floor)
