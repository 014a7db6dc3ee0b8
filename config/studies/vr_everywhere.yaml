# Issue 13: GAIL-VR's variance regularizer on the other adversarial algorithms. The runs without
# it are the main table's (config/studies/paper.yaml, same seeds and settings); these add
# vr_lambda 0.1 in the shipped per_step form.
#   rosrun gail_vr study config/studies/vr_everywhere.yaml --jobs 1
tasks: [hopper, inverted_pendulum]
algorithms: [wgail, gail_gp]
seeds: [1, 2, 3]
demos: 4
variants:
  vr0.1: {params: {vr_lambda: 0.1, vr_scale: per_step}}
