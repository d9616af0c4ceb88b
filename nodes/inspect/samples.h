#pragma once
// The project's message types as text and back: echo's readable printing of every type, and
// pub's YAML for agents' observations and actions (an unknown field, a wrong length or a value
// of the wrong kind throws InputError naming the field).
#include <dds/dds.h>
#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "nodes/dds/dds.h"
#include "nodes/dds/msgs.h"

namespace rdh::nodes::inspect {

// One of the project's types: its descriptor and its printer (the sample, `full`: every value of
// long sequences).
struct KnownType {
  const dds_topic_descriptor_t* descriptor;
  std::function<std::string(const void*, bool)> print;
};

// Every project type by DDS type name (rdhnet_msgs::msg::dds_::Observation_).
const std::map<std::string, KnownType>& KnownTypes();

// An observation from YAML, with the storage its sequences borrow once bound.
struct ObservationSample {
  msg::Observation m{};
  std::vector<float> position, flat;
  std::vector<msg::ObservedEntity> others;
  const msg::Observation& Bind() {
    dds::Borrow(m.own_position, position);
    dds::Borrow(m.flat, flat);
    dds::Borrow(m.others, others);
    return m;
  }
};

// Missing fields are 0; `others` is a list of {kind, x, y, vx, vy}.
ObservationSample ParseObservation(const YAML::Node& node);
msg::Action ParseAction(const YAML::Node& node);

}  // namespace rdh::nodes::inspect
