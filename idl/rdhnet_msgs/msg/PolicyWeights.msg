# One chunk of a weights blob (the newest blob's chunks stay in the topic's transient-local history).
uint64 version
string architecture
uint32 chunk
uint32 num_chunks
uint32 total_size
uint8[] data
