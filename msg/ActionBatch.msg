# One lock-step action for every environment of a simulator node.
uint64 seq            # sequence number; the StepBatch reply carries the same
uint32 num_envs
uint32 act_dim
float64[] actions     # num_envs x act_dim, row-major (env 0 first)
