#include "nodes/run/yaml_section.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace rdh::nodes {
namespace {

std::string Show(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "null";
}

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Follows the parser's events with a stack of open collections; in a mapping every other node is
// a key, and a scalar key seen before in the same mapping is a duplicate.
class DuplicateKeyFinder : public YAML::EventHandler {
 public:
  explicit DuplicateKeyFinder(std::string file) : file_(std::move(file)) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override { Node(nullptr, {}); }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { Node(nullptr, {}); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    Node(&value, mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Open(false, mark);
  }
  void OnSequenceEnd() override { stack_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Open(true, mark);
  }
  void OnMapEnd() override { stack_.pop_back(); }

 private:
  struct Frame {
    bool is_map = false;
    bool at_key = true;                // a mapping's next node is a key
    std::string path;                  // key path of this collection ("" at the top)
    std::string last_key;              // the key whose value is being read
    std::map<std::string, int> lines;  // key -> 1-based line of its first occurrence
  };

  // A node that opens nothing (scalar, null, alias); `key` is null for non-scalars.
  void Node(const std::string* key, const YAML::Mark& mark) {
    if (stack_.empty() || !stack_.back().is_map) return;
    Frame& f = stack_.back();
    if (f.at_key) {
      f.last_key = key ? *key : std::string();
      if (key) {
        const auto [it, fresh] = f.lines.emplace(*key, mark.line + 1);
        if (!fresh) {
          const std::string full = f.path.empty() ? *key : f.path + "." + *key;
          throw ConfigError(file_ + ": key " + full + " appears twice (lines " +
                            std::to_string(it->second) + " and " + std::to_string(mark.line + 1) +
                            "); keep one");
        }
      }
    }
    f.at_key = !f.at_key;
  }

  void Open(bool is_map, const YAML::Mark&) {
    std::string path;
    if (!stack_.empty()) {
      Frame& parent = stack_.back();
      if (parent.is_map) {
        // A collection as a key has no name; as a value it is the section of the last key.
        if (!parent.at_key)
          path = parent.path.empty() ? parent.last_key : parent.path + "." + parent.last_key;
        parent.at_key = !parent.at_key;
      } else {
        path = parent.path + "[]";
      }
    }
    stack_.push_back(Frame{is_map, true, path, {}, {}});
  }

  std::string file_;
  std::vector<Frame> stack_;
};

}  // namespace

void RejectDuplicateKeys(const std::string& yaml_text, const std::string& file) {
  std::istringstream in(yaml_text);
  YAML::Parser parser(in);
  DuplicateKeyFinder finder(file);
  try {
    while (parser.HandleNextDocument(finder)) {
    }
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ": not valid YAML (line " + std::to_string(e.mark.line + 1) +
                      "): " + e.msg);
  }
}

YamlSection::YamlSection(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError(file_ + ": " + (path_.empty() ? std::string("the document") : path_) +
                      " must be a mapping of keys to values, got " + Show(node_));
  }
}

std::string YamlSection::FullKey(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlSection::Fail(const std::string& key, const std::string& rule,
                       const std::string& got) const {
  throw ConfigError(file_ + ": " + FullKey(key) + " " + rule + ", got " + got);
}

bool YamlSection::Has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlSection::Scalar(const std::string& key, const char* type_rule) const {
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) Fail(key, type_rule, Show(n));
  return n;
}

int64_t YamlSection::Int(const std::string& key, int64_t fallback, int64_t min, int64_t max) {
  read_.push_back(key);
  if (!Has(key)) return fallback;
  const YAML::Node n = Scalar(key, "must be an integer");
  int64_t v = 0;
  if (!YAML::convert<int64_t>::decode(n, v)) Fail(key, "must be an integer", Show(n));
  if (v < min || v > max) {
    Fail(key, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]", Show(n));
  }
  return v;
}

double YamlSection::Real(const std::string& key, double fallback, double min, double max,
                         bool max_exclusive) {
  read_.push_back(key);
  if (!Has(key)) return fallback;
  const YAML::Node n = Scalar(key, "must be a number");
  double v = 0;
  if (!YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    Fail(key, "must be a finite number", Show(n));
  }
  if (v < min || v > max || (max_exclusive && v == max)) {
    Fail(key, "must be in [" + Num(min) + ", " + Num(max) + (max_exclusive ? ")" : "]"), Show(n));
  }
  return v;
}

bool YamlSection::Bool(const std::string& key, bool fallback) {
  read_.push_back(key);
  if (!Has(key)) return fallback;
  const YAML::Node n = Scalar(key, "must be true or false");
  bool v = false;
  if (!YAML::convert<bool>::decode(n, v)) Fail(key, "must be true or false", Show(n));
  return v;
}

std::string YamlSection::String(const std::string& key, const std::string& fallback) {
  read_.push_back(key);
  if (!Has(key)) return fallback;
  return Scalar(key, "must be a string").Scalar();
}

std::string YamlSection::Choice(const std::string& key, const std::string& fallback,
                                std::initializer_list<const char*> choices) {
  return Choice(key, fallback, std::vector<std::string>(choices.begin(), choices.end()));
}

std::string YamlSection::Choice(const std::string& key, const std::string& fallback,
                                const std::vector<std::string>& choices) {
  const std::string v = String(key, fallback);
  if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  Fail(key, "must be one of {" + list + "}", "'" + v + "'");
}

YamlSection YamlSection::Child(const std::string& key) {
  read_.push_back(key);
  return YamlSection(node_.IsMap() ? node_[key] : YAML::Node(), file_, FullKey(key));
}

void YamlSection::RejectUnknownKeys(const std::vector<std::string>& also_valid) const {
  if (!node_.IsMap()) return;
  std::vector<std::string> valid = read_;
  valid.insert(valid.end(), also_valid.begin(), also_valid.end());
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
    std::string list;
    for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
    throw ConfigError(file_ + ": unknown key '" + FullKey(key) + "' (valid keys" +
                      (path_.empty() ? std::string() : " of " + path_) + ": " + list + ")");
  }
}

void ApplyOverrides(YAML::Node& root, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ConfigError("--set " + o + ": expected key=value (for example sim.num_agents=5)");
    }
    const std::string path = o.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw ConfigError("--set " + o + ": the value is not valid YAML: " + e.msg);
    }
    if (!root.IsMap()) root = YAML::Node(YAML::NodeType::Map);
    YAML::Node cur = root;
    std::stringstream parts(path);
    std::string part, next;
    std::getline(parts, part, '.');
    while (std::getline(parts, next, '.')) {
      if (part.empty()) throw ConfigError("--set " + o + ": empty key component in '" + path + "'");
      if (!cur[part].IsDefined() || cur[part].IsNull()) cur[part] = YAML::Node(YAML::NodeType::Map);
      if (!cur[part].IsMap()) {
        throw ConfigError("--set " + o + ": '" + part + "' is not a section");
      }
      YAML::Node child = cur[part];
      cur.reset(child);
      part = next;
    }
    if (part.empty()) throw ConfigError("--set " + o + ": empty key component in '" + path + "'");
    cur[part] = value;
  }
}

}  // namespace rdh::nodes
