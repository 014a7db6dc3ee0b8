# The study runner's end-to-end test (test/python/test_study.py): a few thousand env steps a run.
tasks: [inverted_pendulum]
algorithms: [gail, gail_vr]
seeds: [1, 2]
demos: 2
steps: 4096
params: {eval_episodes: 4}
