# DAgger (Ross et al. 2011): behaviour cloning on states the learner visits, labelled by an expert
# (train.launch: a policy_node serving data/experts/<task>.ck on /expert/get_actions, where a
# teleoperation program could stand in). Iteration i's rollout takes the expert's action at a step
# with probability beta_i = beta_decay^(i-1), the learner's otherwise; every keep_every-th visited
# step of each env joins the dataset (which starts as the demonstrations), and the policy takes
# `updates` minibatch steps (bc/batch_size, bc/learning_rate) on the whole dataset per iteration.
algorithm: dagger
dagger:
  beta_decay: 0.9
  updates: 200
  keep_every: 20
bc:
  batch_size: 64
  learning_rate: 1.0e-3
