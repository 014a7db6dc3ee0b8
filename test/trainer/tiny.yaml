# Trainer overrides for the rostests (test/trainer/*.test): the task and algorithm files stay
# the defaults, only the sizes shrink so that a session is a few seconds of one core.
num_steps: 64             # per env per iteration
policy_hidden: [16, 16]
value_hidden: [16, 16]
ppo:
  epochs: 2
  minibatches: 4
discriminator:
  hidden: [16, 16]
disc_minibatches: 2
eval_episodes: 2
connect_timeout: 30
