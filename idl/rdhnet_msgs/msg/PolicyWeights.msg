# One chunk of a weights blob. (The DDS type keys on `chunk`; ROS 2 messages are keyless.)
uint64 version
string architecture
uint32 chunk
uint32 num_chunks
uint32 total_size
uint8[] data
