#include "nodes/inspect/samples.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <type_traits>

#include "nodes/base/input_error.h"

namespace rdh::nodes::inspect {
namespace {

struct Printer {
  std::ostringstream out;
  bool full = false;
  template <typename T>
  void Seq(const char* name, const T* data, uint32_t n) {
    out << name << ": [";
    const uint32_t shown = full ? n : std::min<uint32_t>(n, 8);
    for (uint32_t i = 0; i < shown; ++i) out << (i ? ", " : "") << +data[i];
    if (shown < n) out << ", ... (" << n << " values)";
    out << "]\n";
  }
  template <typename S>
  void Seq(const char* name, const S& s) {
    Seq(name, s._buffer, s._length);
  }
  template <typename T>
  void Field(const char* name, const T& v) {
    out << name << ": " << +v << "\n";
  }
  void Field(const char* name, bool v) { out << name << ": " << (v ? "true" : "false") << "\n"; }
  void Field(const char* name, const char* v) { out << name << ": '" << (v ? v : "") << "'\n"; }
};

void Print(Printer& p, const msg::WorldState& m) {
  p.Field("episode", m.episode);
  p.Field("step", m.step);
  p.Field("test", m.test);
  p.Field("reward", m.reward);
  p.Field("episode_return", m.episode_return);
  p.out << "entities:\n";
  for (uint32_t i = 0; i < m.entities._length; ++i) {
    const msg::Entity& e = m.entities._buffer[i];
    p.out << "- {kind: " << +e.kind << ", x: " << e.x << ", y: " << e.y << ", vx: " << e.vx
          << ", vy: " << e.vy << ", radius: " << e.radius << "}\n";
  }
}
void Print(Printer& p, const msg::Observation& m) {
  p.Field("episode", m.episode);
  p.Field("step", m.step);
  p.Field("test", m.test);
  p.Field("agent", m.agent);
  p.Seq("own_velocity", m.own_velocity, 2);
  p.Seq("own_position", m.own_position);
  p.out << "others:\n";
  for (uint32_t i = 0; i < m.others._length; ++i) {
    const msg::ObservedEntity& e = m.others._buffer[i];
    p.out << "- {kind: " << +e.kind << ", x: " << e.x << ", y: " << e.y << ", vx: " << e.vx
          << ", vy: " << e.vy << "}\n";
  }
  p.Seq("flat", m.flat);
}
void Print(Printer& p, const msg::Action& m) {
  p.Field("agent", m.agent);
  p.Field("episode", m.episode);
  p.Field("step", m.step);
  p.Field("policy_version", m.policy_version);
  p.Seq("force", m.force, 2);
}
void Print(Printer& p, const msg::Transition& m) {
  p.Field("episode", m.episode);
  p.Field("step", m.step);
  p.Field("last", m.last);
  p.Seq("state", m.state);
  p.Seq("entity_pos", m.entity_pos);
  p.Seq("entity_vel", m.entity_vel);
  p.Seq("own_vel", m.own_vel);
  p.Seq("own_pos", m.own_pos);
  p.Seq("flat", m.flat);
  p.Seq("actions", m.actions);
  p.Field("reward", m.reward);
  p.Field("terminal", m.terminal);
  p.Seq("versions", m.versions);
  p.Seq("missed", m.missed);
}
void Print(Printer& p, const msg::PolicyWeights& m) {
  p.Field("version", m.version);
  p.Field("architecture", m.architecture);
  p.Field("chunk", m.chunk);
  p.Field("num_chunks", m.num_chunks);
  p.Field("total_size", m.total_size);
  p.Seq("data", m.data);
}
void Print(Printer& p, const msg::NodeStatus& m) {
  p.Field("node", m.node);
  p.Field("state", m.state);
  p.Field("policy_version", m.policy_version);
  p.Field("episode", m.episode);
  p.Field("env_steps", m.env_steps);
  p.Field("received", m.received);
  p.Field("rejected", m.rejected);
  p.Field("missed", m.missed);
  p.Field("write_failures", m.write_failures);
  p.Field("gradient_steps", m.gradient_steps);
  p.Field("uptime", m.uptime);
  p.Field("run", m.run);
}
void Print(Printer& p, const msg::EpisodeSummary& m) {
  p.Field("episode", m.episode);
  p.Field("test", m.test);
  p.Field("episode_return", m.episode_return);
  p.Field("env_steps", m.env_steps);
  p.Field("missed_actions", m.missed_actions);
}
void Print(Printer& p, const msg::Evaluation& m) {
  p.Field("env_steps", m.env_steps);
  p.Field("episodes", m.episodes);
  p.Field("mean", m.mean);
  p.Field("std", m.std);
  p.Seq("returns", m.returns);
}

template <typename T>
KnownType Known() {
  return {dds::MsgType<T>::descriptor(), [](const void* sample, bool full) {
            Printer p;
            p.full = full;
            Print(p, *static_cast<const T*>(sample));
            return p.out.str();
          }};
}

// The fields of one YAML mapping, read by name; Done() refuses any it did not read.
class Fields {
 public:
  Fields(const YAML::Node& node, std::string what) : node_(node), what_(std::move(what)) {
    if (!node.IsMap()) throw InputError(what_ + ": expected a mapping such as {step: 3, ...}");
  }
  template <typename T>
  T Get(const std::string& key, T fallback) {
    used_.insert(key);
    const YAML::Node v = node_[key];
    if (!v) return fallback;
    try {
      return v.as<T>();
    } catch (const YAML::Exception&) {
      throw InputError(what_ + "." + key + ": cannot read '" + YAML::Dump(v) + "' as " + Kind<T>());
    }
  }
  std::vector<float> Floats(const std::string& key, int exact = -1) {
    const auto out = Get<std::vector<float>>(key, {});
    if (exact >= 0 && node_[key] && static_cast<int>(out.size()) != exact) {
      throw InputError(what_ + "." + key + ": expected " + std::to_string(exact) +
                       " numbers, got " + std::to_string(out.size()));
    }
    return out;
  }
  YAML::Node Node(const std::string& key) {
    used_.insert(key);
    return node_[key];
  }
  void Done() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!used_.count(key)) {
        std::string known;
        for (const std::string& k : used_) known += (known.empty() ? "" : ", ") + k;
        throw InputError(what_ + ": unknown field '" + key + "' (fields: " + known + ")");
      }
    }
  }

 private:
  template <typename T>
  static std::string Kind() {
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    if constexpr (std::is_floating_point_v<T>) return "a number";
    if constexpr (std::is_integral_v<T>) return "a non-negative integer";
    return "a list of numbers";
  }
  YAML::Node node_;
  std::string what_;
  std::set<std::string> used_;
};

}  // namespace

const std::map<std::string, KnownType>& KnownTypes() {
  static const std::map<std::string, KnownType> types = [] {
    std::map<std::string, KnownType> m;
    auto add = [&m](KnownType k) { m.emplace(k.descriptor->m_typename, k); };
    add(Known<msg::WorldState>());
    add(Known<msg::Observation>());
    add(Known<msg::Action>());
    add(Known<msg::Transition>());
    add(Known<msg::PolicyWeights>());
    add(Known<msg::NodeStatus>());
    add(Known<msg::EpisodeSummary>());
    add(Known<msg::Evaluation>());
    return m;
  }();
  return types;
}

ObservationSample ParseObservation(const YAML::Node& node) {
  Fields f(node, "Observation");
  ObservationSample s;
  s.m.episode = f.Get<uint32_t>("episode", 0);
  s.m.step = f.Get<uint32_t>("step", 0);
  s.m.test = f.Get<bool>("test", false);
  s.m.agent = f.Get<uint32_t>("agent", 0);
  const std::vector<float> vel = f.Floats("own_velocity", 2);
  if (!vel.empty()) std::copy(vel.begin(), vel.end(), s.m.own_velocity);
  s.position = f.Floats("own_position");
  s.flat = f.Floats("flat");
  const YAML::Node others = f.Node("others");
  if (others && !others.IsSequence()) {
    throw InputError("Observation.others: expected a list of {kind, x, y, vx, vy}");
  }
  for (size_t i = 0; others && i < others.size(); ++i) {
    Fields e(others[i], "Observation.others[" + std::to_string(i) + "]");
    msg::ObservedEntity x{};
    x.kind = static_cast<uint8_t>(e.Get<unsigned>("kind", 0));
    x.x = e.Get<float>("x", 0), x.y = e.Get<float>("y", 0);
    x.vx = e.Get<float>("vx", 0), x.vy = e.Get<float>("vy", 0);
    e.Done();
    s.others.push_back(x);
  }
  f.Done();
  return s;
}
msg::Action ParseAction(const YAML::Node& node) {
  Fields f(node, "Action");
  msg::Action m{};
  m.agent = f.Get<uint32_t>("agent", 0);
  m.episode = f.Get<uint32_t>("episode", 0);
  m.step = f.Get<uint32_t>("step", 0);
  m.policy_version = f.Get<uint64_t>("policy_version", 0);
  const std::vector<float> force = f.Floats("force", 2);
  if (!force.empty()) std::copy(force.begin(), force.end(), m.force);
  f.Done();
  return m;
}

}  // namespace rdh::nodes::inspect
