# Issue 10: are mean-action demonstrations what saturates the discriminator? The shipped bags hold
# the experts' mean actions, free of noise, while the discriminator sees the policy's sampled
# actions, whose noise the log-std floor keeps at e^-2 or more: a tell the policy can never remove.
# These runs train on the experts' sampled actions instead, the main table's settings otherwise.
#   scripts/make_demos.sh --sampled walker2d      (the bag, into build/demos_sampled)
#   rosrun gail_vr study config/studies/sampled_demos.yaml --jobs 2
tasks: [walker2d]   # the clearest saturation of the main table; its expert's noise (e^-1.7 to e^-2.3) is the floor's
algorithms: [gail, gail_vr]
seeds: [1, 2, 3]
demos: 4
demos_bag: build/demos_sampled/{task}.bag
variants:
  sampled: {}
