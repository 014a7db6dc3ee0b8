# One lock-step action for environments [first_env, first_env + num_envs) of a simulator node
# (all of them, or one group of a pipelined trainer).
uint64 session        # the session of the client's last ~reset reply; a batch of another session is refused
uint64 seq            # sequence number, +1 per batch to this node; the StepBatch reply carries the same
uint32 first_env
uint32 num_envs
uint32 act_dim
float64[] actions     # num_envs x act_dim, row-major (env first_env first)
