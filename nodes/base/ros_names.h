#pragma once
// ROS 2's mapping of topic names onto DDS, for the DDS layer and for the configuration check of
// runtime.namespace (which must not need DDS to say a namespace is bad).
#include <string>

namespace rdh::nodes {

// ("", "agent_0/observation") -> "rt/agent_0/observation", ("exp1", "world/state") ->
// "rt/exp1/world/state". Throws std::invalid_argument on characters Cyclone rejects.
std::string TopicName(const std::string& ns, const std::string& relative);

// The ROS 2 namespace of a run's nodes (its processes in `ros2 node list`): "/rdh" for the
// default run, "/rdh/<ns>" for runtime.namespace <ns>; the names match the DDS Security enclaves.
std::string NodeNamespace(const std::string& ns);

}  // namespace rdh::nodes
