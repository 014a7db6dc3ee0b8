# The first real study (issue 9): GAIL against GAIL-VR on hopper and reacher, 4 demonstration
# episodes, each task's budget, 3 seeds; GAIL-VR with the shipped per_step regularizer and with
# the paper's form at the same lambda.   rosrun gail_vr study config/studies/small.yaml --jobs 2
tasks: [hopper, reacher]
algorithms: [gail, gail_vr]
seeds: [1, 2, 3]
demos: 4
variants:
  default: {}
  vr_paper: {params: {vr_scale: paper}, algorithms: [gail_vr]}
