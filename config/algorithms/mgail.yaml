# MGAIL (Baram et al. 2017): gail's discriminator, and a policy trained by backpropagating its
# score log D through a learned forward model s' = s + m([s; a]) over chunks of `horizon`
# real steps (core/mgail.h), instead of PPO. The policy's learning rate is policy/learning_rate
# (the task's), annealed; ppo/max_grad_norm clips its gradient.
# vr_lambda must stay 0: GAIL-VR's regularizer acts on a critic's advantages, and mgail has none.
algorithm: mgail
disc_epochs: 1
disc_minibatches: 4
reward_normalization: none
discriminator:
  hidden: [100, 100]
  learning_rate: 3.0e-4
mgail:
  model_hidden: [200, 200]
  model_learning_rate: 1.0e-3
  model_epochs: 5
  model_minibatches: 32
  horizon: 16
  epochs: 5
  minibatches: 8
