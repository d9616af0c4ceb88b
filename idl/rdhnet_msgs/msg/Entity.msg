# One entity of the world, in world coordinates.
uint8 KIND_AGENT=0
uint8 KIND_PREY=1
uint8 KIND_LANDMARK=2
uint8 KIND_OBSTACLE=3
uint8 kind
float64 x
float64 y
float64 vx
float64 vy
float64 radius
