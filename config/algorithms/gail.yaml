# GAIL (Ho & Ermon 2016): BCE discriminator, fake reward -log(1 - D).
# vr_lambda > 0 (with vr_scale, as in gail_vr.yaml) adds GAIL-VR's variance regularizer to this
# discriminator; 0 (the default) leaves it as published.
algorithm: gail
disc_epochs: 1
disc_minibatches: 4
reward_normalization: none
discriminator:
  hidden: [100, 100]
  learning_rate: 3.0e-4
