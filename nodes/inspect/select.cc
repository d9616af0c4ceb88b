#include "nodes/inspect/select.h"

#include <algorithm>
#include <cstdio>
#include <iterator>

#include "nodes/base/input_error.h"

namespace rdh::nodes::inspect {

TopicArg::TopicArg(std::string name) : given(std::move(name)) {
  if (!given.empty()) dds = DdsTopicName(given);
}

std::string TopicArg::Sought() const {
  return given == dds || given.rfind('/', 0) == 0 ? "'" + dds + "'"
                                                  : "'" + given + "' or '" + dds + "'";
}

TopicEndpoints Select(const TopicArg& arg, const std::vector<Endpoint>& all, bool writers_only) {
  TopicEndpoints out;
  std::copy_if(all.begin(), all.end(), std::back_inserter(out.endpoints), [&](const Endpoint& e) {
    return (e.writer || !writers_only) && (e.topic == arg.dds || e.topic == arg.given);
  });
  // The name as given when a topic of exactly that name exists, else its DDS form.
  const bool exact = std::any_of(out.endpoints.begin(), out.endpoints.end(),
                                 [&arg](const Endpoint& e) { return e.topic == arg.given; });
  out.topic = exact ? arg.given : arg.dds;
  std::erase_if(out.endpoints, [&out](const Endpoint& e) { return e.topic != out.topic; });
  return out;
}

TopicEndpoints EndpointsOf(dds::Participant& p, const TopicArg& arg, double wait,
                           bool writers_only) {
  if (!writers_only) return Select(arg, Discover(p, wait).endpoints, false);
  const auto seen = [&](const std::vector<Endpoint>& all) {
    return !Select(arg, all, true).endpoints.empty();
  };
  return Select(arg, Discover(p, wait, seen).endpoints, true);
}

std::string AfterWait(double wait) {
  char text[48];
  std::snprintf(text, sizeof text, "(after %.1f s)", wait);
  return text;
}

void ThrowNotFound(const TopicArg& arg, double wait, const std::string& what) {
  throw InputError("topic " + arg.Sought() + " " + what + " the domain " + AfterWait(wait) +
                   "; see `rdh_topic list`");
}

TopicFilter::TopicFilter(const std::string& option, const std::string& regex) {
  if (regex.empty()) return;
  try {
    regex_.emplace(regex, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw InputError(option + " '" + regex + "': not a regular expression (" + e.what() + ")");
  }
}

bool TopicFilter::Excludes(const std::string& dds_topic) const {
  return regex_ && (std::regex_search(dds_topic, *regex_) ||
                    std::regex_search(Ros2TopicName(dds_topic), *regex_));
}

}  // namespace rdh::nodes::inspect
