# One replay slot of a training episode (simulator -> learner).
uint32 episode
uint32 step
bool last
float32[] state
float32[] entity_pos
float32[] entity_vel
float32[] own_vel
float32[] own_pos
float32[] flat
float32[] actions
float64 reward
bool terminal
uint64[] versions
uint8[] missed
