# Issue 10's first probe of the regularizer's strength (docs/RESULTS.md): per_step lambdas 10 to
# 1000 times the shipped 0.1, and the centered f (vr_center) at the paper's lambda 0.01.
#   rosrun gail_vr study config/studies/vr_probe.yaml --jobs 2
tasks: [hopper, reacher]
algorithms: [gail_vr]
seeds: [1, 2]
demos: 4
variants:
  per_step_1: {params: {vr_lambda: 1}}
  per_step_10: {params: {vr_lambda: 10}}
  per_step_100: {params: {vr_lambda: 100}}
  paper_centered_0.01: {params: {vr_scale: paper, vr_center: true, vr_lambda: 0.01}}
  paper_centered_0.1: {params: {vr_scale: paper, vr_center: true}, seeds: [1]}
