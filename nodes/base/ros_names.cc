#include "nodes/base/ros_names.h"

#include <stdexcept>

namespace rdh::nodes {

std::string TopicName(const std::string& ns, const std::string& relative) {
  std::string name = "rt/";
  if (!ns.empty()) name += ns + "/";
  name += relative;
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '/';
    if (!ok || (c == '/' && i + 1 < name.size() && name[i + 1] == '/') || name.back() == '/') {
      throw std::invalid_argument("topic name '" + name +
                                  "': use letters, digits, '_' and single '/' only");
    }
  }
  return name;
}

std::string NodeNamespace(const std::string& ns) { return ns.empty() ? "/rdh" : "/rdh/" + ns; }

}  // namespace rdh::nodes
