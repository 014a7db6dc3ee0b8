# GAIL-VR: GAIL whose discriminator loss is BCE - vr_lambda * (1 - gamma)^2 * f (DESIGN 4.2).
algorithm: gail_vr
vr_lambda: 0.1            # the paper finds 0.01 - 0.43 helps
disc_epochs: 1
disc_minibatches: 4
reward_normalization: none
discriminator:
  hidden: [100, 100]
  learning_rate: 3.0e-4
