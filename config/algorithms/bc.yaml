# Behaviour cloning: one BC epoch per iteration; the rollout only measures the true return.
algorithm: bc
bc:
  epochs: 100
  batch_size: 64
  learning_rate: 1.0e-3
  validation_fraction: 0.1
