# A node's heartbeat.

# The states a node goes through (state).
string STATE_STARTING="starting"
string STATE_READY="ready"
string STATE_RUNNING="running"
string STATE_STOPPING="stopping"
string STATE_DONE="done"

string node
string state
uint64 policy_version
int64 episode
uint64 env_steps
uint64 received
uint64 rejected
uint64 missed
uint64 write_failures
uint64 gradient_steps
float64 uptime
# The run folder the node serves (set by train.sh and evaluate.sh); empty when started by hand.
string run
