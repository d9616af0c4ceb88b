# One greedy evaluation round.
uint64 env_steps
uint64 episodes
float64 mean
float64 std
float64[] returns
