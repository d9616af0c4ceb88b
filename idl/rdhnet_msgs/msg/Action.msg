# One agent's force for step `step`, in its own frame, components in [-1, 1].
uint32 agent
uint32 episode
uint32 step
uint64 policy_version
float32[2] force
