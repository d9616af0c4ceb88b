#pragma once
// The project's ROS 2 interface definitions (idl/rdhnet_msgs/msg/*.msg, compiled in), as
// `ros2 interface show` prints them, and the IDL declaration rosidl derives from each field: what
// idl/dds/*.idl must say for a ROS 2 node built from the .msg files to read the same bytes.
#include <map>
#include <string>
#include <vector>

namespace rdh::nodes::inspect {

// Every interface by its short name ("Observation") -> its .msg text.
const std::map<std::string, std::string>& Interfaces();

// The short name of an interface given as Observation, rdhnet_msgs/msg/Observation or the DDS
// type name rdhnet_msgs::msg::dds_::Observation_; "" if it is none of the project's.
std::string InterfaceName(const std::string& any);

// A field of a .msg ("float32[2] own_velocity"); constants and comments are not fields.
struct MsgField {
  std::string type, name;
};
std::vector<MsgField> MsgFields(const std::string& msg);

// The member rosidl generates for a field, whitespace-normalised: "float own_velocity[2]",
// "sequence<float> flat", "sequence<rdhnet_msgs::msg::dds_::ObservedEntity_> others".
std::string IdlDeclaration(const MsgField& field);

// The definition as a ros2msg schema (what ros2 bag stores in an MCAP file): the .msg text, then
// each message it uses, at any depth, once, after a line of 80 '=' and "MSG: rdhnet_msgs/msg/X".
// Empty for a name that is none of the project's.
std::string Ros2MsgSchema(const std::string& any);

// `interface show`: the definition as written, each nested message's definition indented by a
// tab under the field that uses it, as ros2 prints it. Throws InputError naming the interfaces
// for a name that is none of them.
std::string ShowInterface(const std::string& any);

}  // namespace rdh::nodes::inspect
