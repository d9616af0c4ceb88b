#include "nodes/inspect/text.h"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <sstream>

namespace rdh::nodes::inspect {

std::string FieldOf(const std::string& text, const std::string& field) {
  std::istringstream in(text);
  std::string line, out;
  bool inside = false;
  while (std::getline(in, line)) {
    const bool item = line.rfind("- ", 0) == 0;
    if (!item) inside = line.rfind(field + ":", 0) == 0;
    if (inside) out += line + "\n";
  }
  return out;
}

std::string CsvLine(const std::string& yaml) {
  std::string line;
  const std::function<void(const YAML::Node&)> add = [&](const YAML::Node& n) {
    if (n.IsMap()) {
      for (const auto& kv : n) add(kv.second);
    } else if (n.IsSequence()) {
      for (const auto& v : n) add(v);
    } else {
      line += (line.empty() ? "" : ",") + (n.IsNull() ? std::string() : n.Scalar());
    }
  };
  add(YAML::Load(yaml));
  return line + "\n";
}

}  // namespace rdh::nodes::inspect
