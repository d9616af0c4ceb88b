# The whole world after a step.
uint32 episode
uint32 step
bool test
float64 reward
float64 episode_return
Entity[] entities
