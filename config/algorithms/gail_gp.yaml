# GAIL with a gradient penalty kappa * E[(|grad_x logit(x_hat)| - 1)^2] on interpolates.
# vr_lambda > 0 (with vr_scale, as in gail_vr.yaml) adds GAIL-VR's variance regularizer to this
# discriminator; 0 (the default) leaves it as published.
algorithm: gail_gp
disc_epochs: 1
disc_minibatches: 4
reward_normalization: none
discriminator:
  hidden: [100, 100]
  learning_rate: 3.0e-4
  gp_coef: 10.0
