#pragma once
// A topic as named on rdh_topic's command line, and its endpoints among those discovered. A name
// is a DDS one (rt/world/state), a ROS 2 one (/world/state, world/state), or a plain DDS topic
// (ddsperf's KS); ROS 2's mapping decides between them only when no topic of exactly the name
// given exists.
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "nodes/dds/dds.h"
#include "nodes/inspect/discovery.h"

namespace rdh::nodes::inspect {

struct TopicArg {
  std::string given;  // as typed: /world/state, world/state, rt/world/state, KS
  std::string dds;    // its ROS 2 mapping: rt/world/state (rt/KS)
  explicit TopicArg(std::string name = "");
  // The names looked for, for messages: 'rt/chatter', or 'KS' or 'rt/KS'.
  std::string Sought() const;
};

// The topic `arg` means among `all`, and its endpoints there (none: not found), or with
// `writers_only` only its writers.
struct TopicEndpoints {
  std::string topic;
  std::vector<Endpoint> endpoints;
};
TopicEndpoints Select(const TopicArg& arg, const std::vector<Endpoint>& all, bool writers_only);

// The same, discovered for the whole `wait`, or with `writers_only` as soon as a writer is seen.
TopicEndpoints EndpointsOf(dds::Participant& p, const TopicArg& arg, double wait,
                           bool writers_only = false);

// "(after 1.5 s)": how long discovery waited, for the messages of what it did not find.
std::string AfterWait(double wait);

// "topic 'x' not found in the domain (after 1.5 s)": the InputError of a verb given a topic the
// domain does not have; `what` says what was missing ("has no publisher in").
[[noreturn]] void ThrowNotFound(const TopicArg& arg, double wait,
                                const std::string& what = "not found in");

// The topics a -x/--exclude REGEX leaves out (bag record -a, bridge): those whose DDS or ROS 2
// name it finds. Empty: none.
class TopicFilter {
 public:
  TopicFilter() = default;
  // Throws InputError naming `option` (e.g. "bag record --exclude") for a bad expression.
  TopicFilter(const std::string& option, const std::string& regex);
  bool Excludes(const std::string& dds_topic) const;

 private:
  std::optional<std::regex> regex_;
};

}  // namespace rdh::nodes::inspect
