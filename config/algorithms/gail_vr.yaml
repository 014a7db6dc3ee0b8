# GAIL-VR: GAIL whose discriminator loss is BCE - vr_lambda * term(f) (docs/ARCHITECTURE.md §4.2), f the mean
# squared deviation of the fake-reward return from the critic.
algorithm: gail_vr
# vr_scale paper: term f, the paper's loss; its lambda range 0.01 - 0.43 belongs to this form.
# vr_scale per_step: term (1 - gamma)^2 f, f in per-step reward units, so that one lambda means the
# same at every horizon; at gamma 0.99 a per_step lambda equals a paper lambda 10^4 times smaller
# (0.1 here is the paper's 1e-5). vr_scale log: term log f, bounded in effect (the push fades as f
# grows) and free of f's scale. docs/RESULTS.md has the measurements of all three.
vr_lambda: 0.1
vr_scale: per_step
disc_epochs: 1
disc_minibatches: 4
reward_normalization: none
discriminator:
  hidden: [100, 100]
  learning_rate: 3.0e-4
