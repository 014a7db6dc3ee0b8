# The first real study (issue 9): GAIL against GAIL-VR on hopper and reacher, 4 demonstration
# episodes, each task's budget, 3 seeds.   rosrun gail_vr study config/studies/small.yaml --jobs 2
tasks: [hopper, reacher]
algorithms: [gail, gail_vr]
seeds: [1, 2, 3]
demos: 4
