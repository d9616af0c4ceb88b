# Another entity as one agent sees it (relative position, velocity), in the agent's frame.
uint8 kind
float32 x
float32 y
float32 vx
float32 vy
