# What one agent observes before step `step`.
uint32 episode
uint32 step
bool test
uint32 agent
float32[2] own_velocity
float32[] own_position
ObservedEntity[] others
float32[] flat
