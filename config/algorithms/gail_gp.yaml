# GAIL with a gradient penalty kappa * E[(|grad_x logit(x_hat)| - 1)^2] on interpolates.
algorithm: gail_gp
disc_epochs: 1
disc_minibatches: 4
reward_normalization: none
discriminator:
  hidden: [100, 100]
  learning_rate: 3.0e-4
  gp_coef: 10.0
