#include "nodes/inspect/interfaces.h"

#include <algorithm>
#include <optional>
#include <sstream>

#include "nodes/base/input_error.h"

namespace rdh::nodes::inspect {
namespace {

const char kPackage[] = "rdhnet_msgs";

// rosidl's IDL names of the .msg primitive types.
std::string IdlType(const std::string& msg_type) {
  static const std::map<std::string, std::string> primitives = {
      {"bool", "boolean"},   {"byte", "octet"},   {"char", "uint8"},    {"float32", "float"},
      {"float64", "double"}, {"int8", "int8"},    {"uint8", "uint8"},   {"int16", "int16"},
      {"uint16", "uint16"},  {"int32", "int32"},  {"uint32", "uint32"}, {"int64", "int64"},
      {"uint64", "uint64"},  {"string", "string"}};
  const auto it = primitives.find(msg_type);
  if (it != primitives.end()) return it->second;
  return std::string(kPackage) + "::msg::dds_::" + msg_type + "_";  // a message of the package
}

// The type without its array suffix: "ObservedEntity[]" -> "ObservedEntity".
std::string BaseType(const std::string& type) { return type.substr(0, type.find('[')); }

// The field one line of a .msg declares, if it declares one (not a comment, a blank or a
// constant).
std::optional<MsgField> FieldOf(std::string line) {
  line = line.substr(0, line.find('#'));
  if (line.find('=') != std::string::npos) return std::nullopt;  // a constant
  std::istringstream words(line);
  MsgField f;
  if (words >> f.type >> f.name) return f;
  return std::nullopt;
}

void Show(const std::string& name, const std::string& indent, std::string& out) {
  std::istringstream in(Interfaces().at(name));
  std::string line;
  while (std::getline(in, line)) {
    out += indent + line + "\n";
    const std::optional<MsgField> f = FieldOf(line);
    if (f && Interfaces().count(BaseType(f->type))) Show(BaseType(f->type), indent + "\t", out);
  }
}

// The messages `name` uses, at any depth, each once, in the order a depth-first walk meets them.
void Dependencies(const std::string& name, std::vector<std::string>& out) {
  for (const MsgField& f : MsgFields(Interfaces().at(name))) {
    const std::string t = BaseType(f.type);
    if (Interfaces().count(t) && std::find(out.begin(), out.end(), t) == out.end()) {
      out.push_back(t);
      Dependencies(t, out);
    }
  }
}

}  // namespace

std::string Ros2MsgSchema(const std::string& any) {
  const std::string name = InterfaceName(any);
  if (name.empty()) return "";
  std::string out = Interfaces().at(name);
  std::vector<std::string> deps;
  Dependencies(name, deps);
  for (const std::string& d : deps) {
    out += "\n" + std::string(80, '=') + "\nMSG: " + kPackage + "/msg/" + d + "\n" +
           Interfaces().at(d);
  }
  return out;
}

std::string InterfaceName(const std::string& any) {
  std::string name = any;
  const std::string prefixes[] = {std::string(kPackage) + "/msg/",
                                  std::string(kPackage) + "::msg::dds_::"};
  for (const std::string& prefix : prefixes) {
    if (name.rfind(prefix, 0) == 0) {
      name = name.substr(prefix.size());
      if (prefix.back() == ':' && !name.empty() && name.back() == '_') name.pop_back();
      break;
    }
  }
  return Interfaces().count(name) ? name : "";
}

std::vector<MsgField> MsgFields(const std::string& msg) {
  std::vector<MsgField> fields;
  std::istringstream in(msg);
  std::string line;
  while (std::getline(in, line)) {
    if (std::optional<MsgField> f = FieldOf(line)) fields.push_back(*f);
  }
  return fields;
}

std::string IdlDeclaration(const MsgField& field) {
  const std::string element = BaseType(field.type);
  const size_t bound = element.find("<=");  // string<=N: a bounded string
  const std::string base = bound == std::string::npos ? IdlType(element)
                                                      : IdlType(element.substr(0, bound)) + "<" +
                                                            element.substr(bound + 2) + ">";
  const size_t open = field.type.find('[');
  if (open == std::string::npos) return base + " " + field.name;
  const std::string size = field.type.substr(open + 1, field.type.size() - open - 2);
  if (size.empty()) return "sequence<" + base + "> " + field.name;  // T[]: unbounded
  if (size.rfind("<=", 0) == 0) {                                   // T[<=N]: bounded
    return "sequence<" + base + ", " + size.substr(2) + "> " + field.name;
  }
  return base + " " + field.name + "[" + size + "]";  // T[N]: an array
}

std::string ShowInterface(const std::string& any) {
  const std::string name = InterfaceName(any);
  if (name.empty()) {
    std::string known;
    for (const auto& [n, text] : Interfaces()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("interface show: '" + any + "' is not one of " + kPackage + "'s (" + known +
                     ")");
  }
  std::string out;
  Show(name, "", out);
  return out;
}

}  // namespace rdh::nodes::inspect
