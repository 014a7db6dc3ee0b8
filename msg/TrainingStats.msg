# Statistics of one training iteration (DESIGN 4.5).
std_msgs/Header header
string algorithm
int64 iteration
int64 env_steps
float64 env_steps_per_sec
float64 learning_rate
int32 episodes            # finished this iteration
int32 diverged_envs       # env steps whose physics diverged (those envs were reset)
float64 true_return       # running mean of the environment return (never used for training)
float64 d_loss            # discriminator BCE (or Wasserstein) part
float64 disc_gp           # gradient penalty, before its coefficient
float64 vr_term           # GAIL-VR term(f) (what vr_lambda multiplies): f the mean squared deviation of the fake return from the critic
string vr_scale           # the form of term: paper (f), per_step ((1 - gamma)^2 f) or log (log f)
float64 disc_expert_accuracy
float64 disc_policy_accuracy
float64 reward_mean
float64 reward_std
float64 reward_median
float64 reward_min
float64 reward_max
float64[] reward_histogram  # counts in equal bins over [reward_min, reward_max]
float64 advantage_variance  # before advantage normalization
float64 value_loss
float64 policy_loss
float64 policy_grad_norm    # before clipping
float64 entropy
float64 approx_kl
float64 clip_fraction
float64 explained_variance
float64 bc_train_nll        # bc: one epoch's; dagger: the iteration's minibatches'
float64 bc_validation_nll   # bc: of the held-out pairs; dagger: of the demonstrations
float64 expert_share        # dagger: beta, the probability that a rollout step took the expert's action
int64 dataset_pairs         # dagger: labelled pairs in the aggregated dataset
float64 model_loss          # mgail: the forward model's mean squared error (normalized observations)
int64 updates               # sac, td3: updates this iteration
float64 update_to_data      # sac, td3: updates per env step this iteration
int64 replay_size           # sac, td3: transitions in the replay buffer
float64 q1                  # sac, td3: the twin critics' mean Q on the update batches
float64 q2
float64 critic_loss         # sac, td3: sum of the twins' mean squared TD errors
float64 actor_loss          # sac: mean(alpha log pi - min Q); td3: -mean Q1 (of the last delayed update)
float64 alpha               # sac: the temperature
float64 sac_entropy         # sac: -mean log pi of the actor's samples
