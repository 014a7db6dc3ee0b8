# GAIL (Ho & Ermon 2016): BCE discriminator, fake reward -log(1 - D).
algorithm: gail
disc_epochs: 1
disc_minibatches: 4
reward_normalization: none
discriminator:
  hidden: [100, 100]
  learning_rate: 3.0e-4
