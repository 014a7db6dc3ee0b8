# Issue 10: gail_vr at the strongest per_step λ before divergence (study vr_probe: λ 1 trains
# hopper like gail, λ 10 diverges) on the two tasks where the discriminator saturates in the main
# table (half_cheetah, walker2d). Does the regularizer hold the advantage variance up there?
#   rosrun gail_vr study config/studies/vr_strong.yaml --jobs 2
tasks: [half_cheetah, walker2d]
algorithms: [gail_vr]
seeds: [1, 2, 3]
demos: 4
variants:
  per_step_1: {params: {vr_lambda: 1.0, vr_scale: per_step}}
