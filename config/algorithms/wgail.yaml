# WGAIL: a Wasserstein critic with gradient penalty; reward = critic output.
algorithm: wgail
disc_epochs: 1
disc_minibatches: 4
reward_normalization: return_std   # the critic's scale drifts; keep PPO's rewards O(1)
discriminator:
  hidden: [100, 100]
  learning_rate: 1.0e-4
  gp_coef: 10.0
