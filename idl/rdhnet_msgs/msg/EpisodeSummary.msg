# Published by the simulator after every episode.
uint32 episode
bool test
float64 episode_return
uint64 env_steps
uint32 missed_actions
