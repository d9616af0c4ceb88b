#include "nodes/run/config_keys.h"

#include <charconv>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>

#include "nodes/base/ros_names.h"

namespace rdh::nodes {
namespace {

constexpr int64_t kMaxAgents = 64;
constexpr int64_t kHuge = int64_t{1} << 40;

// The member a key sets, for a RunConfig or a const one.
#define RDH_MEMBER(expr) \
  [](auto& c) -> auto& { return c.expr; }

// A rule beside other keys, checked once the key is read: calls s.Fail(name, ...) when broken.
using Rule = std::function<void(const YamlSection& s, const std::string& name, const RunConfig& c)>;

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

template <class Get>
ConfigKey Base(std::string section, std::string name, std::string rule, std::string help, Get get) {
  ConfigKey k;
  k.section = std::move(section);
  k.name = std::move(name);
  k.rule = std::move(rule);
  k.help = std::move(help);
  k.write = [get, n = k.name](YAML::Emitter& out, const RunConfig& c) {
    out << YAML::Key << n << YAML::Value << get(c);
  };
  k.text = [get](const RunConfig& c) {
    const auto& v = get(c);
    if constexpr (std::is_floating_point_v<std::decay_t<decltype(v)>>) {
      char buf[32];  // the shortest text that reads back to the same number
      return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    } else {
      YAML::Emitter out;
      out << v;
      return std::string(out.c_str());
    }
  };
  return k;
}

template <class Get>
ConfigKey Int(std::string section, std::string name, Get get, int64_t min, int64_t max,
              std::string help, Rule rule = {}) {
  ConfigKey k = Base(std::move(section), name,
                     "integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]",
                     std::move(help), get);
  k.read = [=](YamlSection& s, RunConfig& c) {
    auto& m = get(c);
    m = static_cast<std::decay_t<decltype(m)>>(s.Int(name, static_cast<int64_t>(m), min, max));
    if (rule) rule(s, name, c);
  };
  return k;
}

template <class Get>
ConfigKey Real(std::string section, std::string name, Get get, double min, double max,
               std::string help, bool max_exclusive = false, Rule rule = {}) {
  ConfigKey k = Base(std::move(section), name,
                     "number in [" + Num(min) + ", " + Num(max) + (max_exclusive ? ")" : "]"),
                     std::move(help), get);
  k.read = [=](YamlSection& s, RunConfig& c) {
    get(c) = s.Real(name, get(c), min, max, max_exclusive);
    if (rule) rule(s, name, c);
  };
  return k;
}

template <class Get>
ConfigKey Bool(std::string section, std::string name, Get get, std::string help) {
  ConfigKey k = Base(std::move(section), name, "true or false", std::move(help), get);
  k.read = [=](YamlSection& s, RunConfig& c) { get(c) = s.Bool(name, get(c)); };
  return k;
}

template <class Get>
ConfigKey String(std::string section, std::string name, Get get, std::string rule, std::string help,
                 Rule check) {
  ConfigKey k = Base(std::move(section), name, std::move(rule), std::move(help), get);
  k.read = [=](YamlSection& s, RunConfig& c) {
    get(c) = s.String(name, get(c));
    check(s, name, c);
  };
  return k;
}

// A key whose values are names: `names` maps each value of the member's type to its name.
template <class Get, class E>
ConfigKey Enum(std::string section, std::string name, Get get,
               std::vector<std::pair<E, std::string>> names, std::string help) {
  std::vector<std::string> choices;
  for (const auto& [v, n] : names) choices.push_back(n);
  std::string list;
  for (const std::string& n : choices) list += (list.empty() ? "" : ", ") + n;
  const auto name_of = [names](E v) {
    for (const auto& [value, n] : names) {
      if (value == v) return n;
    }
    return std::string("?");
  };
  ConfigKey k;
  k.section = std::move(section);
  k.name = name;
  k.rule = "one of {" + list + "}";
  k.help = std::move(help);
  k.read = [=](YamlSection& s, RunConfig& c) {
    const std::string v = s.Choice(name, name_of(get(c)), choices);
    for (const auto& [value, n] : names) {
      if (n == v) get(c) = value;
    }
  };
  k.write = [=](YAML::Emitter& out, const RunConfig& c) {
    out << YAML::Key << name << YAML::Value << name_of(get(c));
  };
  k.text = [=](const RunConfig& c) { return name_of(get(c)); };
  return k;
}

// The names of an enum's values from its Name function.
template <class E, class NameFn>
std::vector<std::pair<E, std::string>> NamesOf(std::initializer_list<E> values, NameFn name) {
  std::vector<std::pair<E, std::string>> out;
  for (E v : values) out.emplace_back(v, std::string(name(v)));
  return out;
}

bool ScenarioHas(const RunConfig& c, const char* param) {
  for (const sim::ScenarioInfo& i : sim::RegisteredScenarios()) {
    if (i.name != c.env.scenario) continue;
    for (const std::string& p : i.params) {
      if (p == param) return true;
    }
  }
  return false;
}

ConfigKey For(ConfigKey k, const char* param) {
  k.applies = [param](const RunConfig& c) { return ScenarioHas(c, param); };
  return k;
}

std::vector<ConfigKey> MakeKeys() {
  using policy::ReferenceMode;
  using policy::StaticVelocity;
  std::vector<ConfigKey> k;
  k.push_back(Int("", "seed", RDH_MEMBER(seed), 0, std::numeric_limits<int64_t>::max(),
                  "the run's master seed (nodes/run/seeds.h derives every stream from it)"));

  // sim: the task (sim/env.h, sim/scenario.h)
  k.push_back(String("sim", "scenario", RDH_MEMBER(env.scenario), "a registered scenario",
                     "navigation (cooperative navigation) or predator_prey",
                     [](const YamlSection& s, const std::string& name, const RunConfig& c) {
                       std::string known;
                       for (const auto& i : sim::RegisteredScenarios()) {
                         if (i.name == c.env.scenario) return;
                         known += (known.empty() ? "" : ", ") + i.name;
                       }
                       s.Fail(name, "must be one of {" + known + "}", "'" + c.env.scenario + "'");
                     }));
  k.push_back(For(Int("sim", "num_agents", RDH_MEMBER(env.params.num_agents), 1, kMaxAgents,
                      "learning agents (predator_prey: predators)"),
                  "num_agents"));
  k.push_back(For(Int("sim", "num_prey", RDH_MEMBER(env.params.num_prey), -1, kMaxAgents,
                      "predator_prey: scripted prey; -1: the paper's table (N/3, at least 1)",
                      [](const YamlSection& s, const std::string& name, const RunConfig& c) {
                        if (c.env.params.num_prey == 0)
                          s.Fail(name, "must be >= 1 (or -1: the paper's table)", "0");
                      }),
                  "num_prey"));
  k.push_back(For(Int("sim", "num_obstacles", RDH_MEMBER(env.params.num_obstacles), -1, kMaxAgents,
                      "immovable obstacles; -1: the scenario's (cn 0, pp 2 per prey)"),
                  "num_obstacles"));
  k.push_back(For(Enum("sim", "reward", RDH_MEMBER(env.params.reward),
                       NamesOf({sim::NavigationReward::kAuthors, sim::NavigationReward::kPairs},
                               sim::NavigationRewardName),
                       "navigation: the authors' reward or the paper's pair matching"),
                  "reward"));
  k.push_back(Int("sim", "episode_limit", RDH_MEMBER(env.episode_limit), 1, 100000,
                  "steps per episode (reaching it is no terminal)"));
  k.push_back(Enum("sim", "frame", RDH_MEMBER(env.frame),
                   NamesOf({sim::ObservationFrame::kWorld, sim::ObservationFrame::kBody},
                           sim::ObservationFrameName),
                   "observations in world axes or each agent's body frame"));
  k.push_back(Bool("sim", "rotate_world", RDH_MEMBER(env.rotate_world),
                   "turn each episode's world by a random angle (the rotation test)"));
  k.push_back(Real("sim.physics", "dt", RDH_MEMBER(env.physics.dt), 1e-6, 10.0, "[s] time step"));
  k.push_back(Real("sim.physics", "damping", RDH_MEMBER(env.physics.damping), 0.0, 1.0,
                   "fraction of velocity lost per step", /*max_exclusive=*/true));
  k.push_back(Real("sim.physics", "contact_force", RDH_MEMBER(env.physics.contact_force), 0.0, 1e6,
                   "[N] contact stiffness"));
  k.push_back(Real("sim.physics", "contact_margin", RDH_MEMBER(env.physics.contact_margin), 1e-9,
                   1.0, "[m] softness of the contact's softplus"));

  // policy: the agent network and how it acts (policy/rdhnet.h, policy/cem.h)
  k.push_back(
      Enum("policy", "network", RDH_MEMBER(policy.network),
           NamesOf({NetworkKind::kRdhNet, NetworkKind::kMlp, NetworkKind::kHpn}, NetworkKindName),
           "the utility (or actor) network"));
  k.push_back(Enum("policy", "references", RDH_MEMBER(policy.references),
                   NamesOf({ReferenceMode::kAll, ReferenceMode::kNearest, ReferenceMode::kRandom},
                           policy::ReferenceModeName),
                   "RDHNet: which entities are reference directions"));
  k.push_back(Int("policy", "num_references", RDH_MEMBER(policy.num_references), 1, 1000,
                  "RDHNet: K for nearest and random"));
  k.push_back(
      Enum("policy", "static_velocity", RDH_MEMBER(policy.static_velocity),
           NamesOf({StaticVelocity::kZero, StaticVelocity::kRelative, StaticVelocity::kDirection},
                   policy::StaticVelocityName),
           "RDHNet: landmarks' and obstacles' velocity in the pair features "
           "(docs/reproducing.md, RDHNet's input)"));
  k.push_back(
      Real("policy", "static_velocity_scale", RDH_MEMBER(policy.static_velocity_scale), 0.0, 1e6,
           "RDHNet: scale of that velocity (relative, direction)", /*max_exclusive=*/false,
           [](const YamlSection& s, const std::string& name, const RunConfig& c) {
             const PolicySection& p = c.policy;
             if (p.static_velocity_scale <= 0) s.Fail(name, "must be > 0", "0");
             if (p.static_velocity == StaticVelocity::kZero && p.static_velocity_scale != 1.0) {
               s.Fail(name, "applies to static_velocity relative or direction; must be 1 with zero",
                      Num(p.static_velocity_scale));
             }
           }));
  k.push_back(Bool("policy", "authors_compat", RDH_MEMBER(policy.authors_compat),
                   "RDHNet: the authors' raw relative velocity and action ReLU"));
  k.push_back(Bool("policy", "fold_head", RDH_MEMBER(policy.fold_head),
                   "RDHNet: fold the head's first layer into the hypernetwork (training "
                   "arithmetic; same function)"));
  {
    ConfigKey squash =
        Enum("policy", "actor_squash", RDH_MEMBER(policy.actor_squash),
             std::vector<std::pair<policy::CemSquash, std::string>>{
                 {policy::CemSquash::kBox, "box"}, {policy::CemSquash::kDisk, "disk"}},
             "network mlp, actor-critic: the actor's tanh per component (the box) or of the "
             "length (the unit disk, as RDHNet's actor always)");
    squash.applies = [](const RunConfig& c) { return c.policy.network == NetworkKind::kMlp; };
    k.push_back(std::move(squash));
  }
  k.push_back(Int("policy.cem", "samples", RDH_MEMBER(policy.cem.samples), 2, 100000,
                  "CEM candidates per iteration"));
  k.push_back(
      Int("policy.cem", "elites", RDH_MEMBER(policy.cem.elites), 2, 100000, "CEM elites refit on",
          [](const YamlSection& s, const std::string& name, const RunConfig& c) {
            if (c.policy.cem.elites > c.policy.cem.samples) {
              s.Fail(name,
                     "must be <= policy.cem.samples (" + std::to_string(c.policy.cem.samples) + ")",
                     std::to_string(c.policy.cem.elites));
            }
          }));
  k.push_back(Int("policy.cem", "iterations", RDH_MEMBER(policy.cem.iterations), 1, 1000,
                  "CEM iterations"));
  k.push_back(Real("policy.cem", "init_std", RDH_MEMBER(policy.cem.init_std), 1e-9, 1e3,
                   "std of the first iteration's Gaussian"));
  k.push_back(Real("policy.cem", "explore_std", RDH_MEMBER(policy.cem.explore_std), 0.0, 10.0,
                   "std of the exploration noise on training actions"));
  k.push_back(Enum("policy.cem", "squash", RDH_MEMBER(policy.cem.squash),
                   std::vector<std::pair<policy::CemSquash, std::string>>{
                       {policy::CemSquash::kBox, "box"}, {policy::CemSquash::kDisk, "disk"}},
                   "actions clipped to the box [-1, 1]^2 or the unit disk"));
  k.push_back(Enum("policy.cem", "frame", RDH_MEMBER(policy.nearest_frame),
                   std::vector<std::pair<bool, std::string>>{{false, "axes"}, {true, "nearest"}},
                   "CEM draws candidates in the observation's axes or the nearest entity's frame"));

  // learner: the algorithm, its schedule and its outputs (learner/comix.h, learner/actor_critic.h)
  k.push_back(Enum("learner", "algorithm", RDH_MEMBER(learner.algorithm), AlgorithmNames(),
                   "comix, covdn (a utility maximised by CEM); facmac, maddpg, iddpg (an actor)"));
  k.push_back(Int("learner", "batch_size", RDH_MEMBER(learner.batch_size), 1, 100000,
                  "episodes per gradient step"));
  k.push_back(Int("learner", "buffer_size", RDH_MEMBER(learner.buffer_size), 1, 10000000,
                  "episodes the replay buffer keeps",
                  [](const YamlSection& s, const std::string&, const RunConfig& c) {
                    if (c.learner.batch_size > c.learner.buffer_size) {
                      s.Fail("batch_size",
                             "must be <= learner.buffer_size (" +
                                 std::to_string(c.learner.buffer_size) + ")",
                             std::to_string(c.learner.batch_size));
                    }
                  }));
  k.push_back(Real("learner", "lr", RDH_MEMBER(learner.comix.lr), 1e-12, 10.0,
                   "Adam learning rate (actor-critic: the actor's)"));
  k.push_back(
      Real("learner", "adam_eps", RDH_MEMBER(learner.comix.adam_eps), 1e-12, 10.0, "Adam epsilon"));
  k.push_back(Real("learner", "gamma", RDH_MEMBER(learner.comix.gamma), 0.0, 1.0, "discount"));
  k.push_back(Real("learner", "grad_clip", RDH_MEMBER(learner.comix.grad_clip), 1e-9, 1e9,
                   "max global gradient norm"));
  k.push_back(
      Enum("learner", "target_update", RDH_MEMBER(learner.comix.target_update),
           std::vector<std::pair<learner::TargetUpdate, std::string>>{
               {learner::TargetUpdate::kSoft, "soft"}, {learner::TargetUpdate::kHard, "hard"}},
           "target networks: Polyak averaging or periodic copies"));
  k.push_back(
      Real("learner", "tau", RDH_MEMBER(learner.comix.tau), 1e-9, 1.0, "soft target update rate"));
  k.push_back(Int("learner", "target_update_interval",
                  RDH_MEMBER(learner.comix.target_update_interval), 1, 100000000,
                  "gradient steps between hard target copies"));
  k.push_back(Int("learner", "mixer_embed", RDH_MEMBER(learner.comix.mixer_embed), 1, 4096,
                  "QMIX mixer width"));
  k.push_back(Bool("learner", "fused_targets", RDH_MEMBER(learner.comix.fused_targets),
                   "RDHNet: targets' CEM on the fused path (same values, faster)"));
  k.push_back(Real("learner", "critic_lr", RDH_MEMBER(learner.actor_critic.critic_lr), 1e-12, 10.0,
                   "actor-critic: the critic's learning rate"));
  k.push_back(Enum("learner", "critic", RDH_MEMBER(learner.critic),
                   NamesOf({NetworkKind::kMlp, NetworkKind::kRdhNet}, NetworkKindName),
                   "facmac, iddpg: the per-agent critic, an MLP or RDHNet's utility"));
  k.push_back(Real("learner", "action_reg", RDH_MEMBER(learner.actor_critic.action_reg), 0.0, 1e6,
                   "actor-critic: weight of the actor's action regulariser"));
  k.push_back(
      Int("learner", "t_max", RDH_MEMBER(learner.t_max), 1, kHuge, "env steps of training"));
  k.push_back(Int("learner", "eval_interval", RDH_MEMBER(learner.eval_interval), 1, kHuge,
                  "env steps between greedy evaluations"));
  k.push_back(Int("learner", "eval_episodes", RDH_MEMBER(learner.eval_episodes), 0, 100000,
                  "episodes per evaluation"));
  k.push_back(Int("learner", "checkpoint_interval", RDH_MEMBER(learner.checkpoint_interval), 1,
                  kHuge, "env steps between checkpoints (and one at the end)"));
  k.push_back(Int("learner", "threads", RDH_MEMBER(learner.threads), 1, 256, "torch threads"));

  // runtime: the processes over DDS (nodes/runtime/)
  k.push_back(
      String("runtime", "namespace", RDH_MEMBER(runtime.ns), "letters, digits, '_' and inner '/'",
             "ROS 2 namespace of every topic: rt/<ns>/agent_0/... (empty: none)",
             [](const YamlSection& s, const std::string& name, const RunConfig& c) {
               try {
                 if (!c.runtime.ns.empty()) TopicName(c.runtime.ns, "x");
               } catch (const std::invalid_argument&) {
                 s.Fail(name, "letters, digits, '_' and single inner '/' only", c.runtime.ns);
               }
             }));
  k.push_back(Int("runtime", "step_timeout_ms", RDH_MEMBER(runtime.step_timeout_ms), 1, 600000,
                  "how long the simulator waits for an agent's action"));
  k.push_back(Int("runtime", "weights_interval", RDH_MEMBER(runtime.weights_interval), 1, 1000000,
                  "gradient steps between weight publications"));
  k.push_back(Int("runtime", "max_episode_lag", RDH_MEMBER(runtime.max_episode_lag), 0, 1000000,
                  "training episodes the simulator may run ahead of the learner"));
  k.push_back(Bool("runtime", "ros_graph", RDH_MEMBER(runtime.ros_graph),
                   "publish ros_discovery_info: the processes as ROS 2 nodes"));
  k.push_back(Real("runtime", "step_hz", RDH_MEMBER(runtime.step_hz), 0.0, 100000.0,
                   "[Hz] the simulator's step rate at most; 0: as fast as the agents answer"));
  return k;
}

}  // namespace

const std::vector<ConfigKey>& ConfigKeys() {
  static const std::vector<ConfigKey> keys = MakeKeys();
  return keys;
}

std::string ConfigReference() {
  const RunConfig defaults;
  std::string out = "| key | default | values | what it sets |\n|---|---|---|---|\n";
  for (const ConfigKey& k : ConfigKeys()) {
    const std::string value = k.text(defaults);
    out += "| `" + k.FullName() + "` | " + (value.empty() ? "\"\"" : "`" + value + "`") + " | " +
           k.rule + " | " + k.help + " |\n";
  }
  return out;
}

}  // namespace rdh::nodes
