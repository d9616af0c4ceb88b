#include "nodes/run/run_config.h"

#include <fstream>
#include <limits>
#include <sstream>

#include "nodes/base/ros_names.h"
#include "nodes/run/seeds.h"

namespace rdh::nodes {
namespace {

constexpr int64_t kMaxAgents = 64;

sim::EnvConfig ReadSim(YamlSection s, uint64_t seed) {
  sim::EnvConfig c;
  c.scenario = s.String("scenario", c.scenario);
  const sim::ScenarioInfo* info = nullptr;
  std::string known;
  for (const auto& i : sim::RegisteredScenarios()) {
    if (i.name == c.scenario) info = &i;
    known += (known.empty() ? "" : ", ") + i.name;
  }
  if (!info) s.Fail("scenario", "must be one of {" + known + "}", "'" + c.scenario + "'");
  auto has_param = [info](const char* p) {
    for (const auto& q : info->params) {
      if (q == p) return true;
    }
    return false;
  };
  if (has_param("num_agents")) {
    c.params.num_agents = static_cast<int>(s.Int("num_agents", c.params.num_agents, 1, kMaxAgents));
  }
  if (has_param("num_prey")) {
    c.params.num_prey = static_cast<int>(s.Int("num_prey", c.params.num_prey, -1, kMaxAgents));
    if (c.params.num_prey == 0) s.Fail("num_prey", "must be >= 1 (or -1: the paper's table)", "0");
  }
  if (has_param("num_obstacles")) {
    c.params.num_obstacles =
        static_cast<int>(s.Int("num_obstacles", c.params.num_obstacles, -1, kMaxAgents));
  }
  if (has_param("reward")) {
    const std::string r = s.Choice("reward", "authors", {"authors", "pairs"});
    c.params.reward =
        r == "authors" ? sim::NavigationReward::kAuthors : sim::NavigationReward::kPairs;
  }
  c.episode_limit = static_cast<int>(s.Int("episode_limit", c.episode_limit, 1, 100000));
  const std::string frame = s.Choice("frame", "world", {"world", "body"});
  c.frame = frame == "world" ? sim::ObservationFrame::kWorld : sim::ObservationFrame::kBody;
  c.rotate_world = s.Bool("rotate_world", c.rotate_world);
  YamlSection p = s.Child("physics");
  c.physics.dt = p.Real("dt", c.physics.dt, 1e-6, 10.0);
  c.physics.damping = p.Real("damping", c.physics.damping, 0.0, 1.0, true);
  c.physics.contact_force = p.Real("contact_force", c.physics.contact_force, 0.0, 1e6);
  c.physics.contact_margin = p.Real("contact_margin", c.physics.contact_margin, 1e-9, 1.0);
  p.RejectUnknownKeys();
  s.RejectUnknownKeys();
  c.seed = seed;
  return c;
}

PolicySection ReadPolicy(YamlSection s) {
  PolicySection p;
  const std::string net = s.Choice("network", "rdhnet", {"rdhnet", "mlp", "hpn"});
  p.network = net == "rdhnet" ? NetworkKind::kRdhNet
              : net == "mlp"  ? NetworkKind::kMlp
                              : NetworkKind::kHpn;
  const std::string refs = s.Choice("references", "random", {"all", "nearest", "random"});
  p.references = refs == "all"       ? policy::ReferenceMode::kAll
                 : refs == "nearest" ? policy::ReferenceMode::kNearest
                                     : policy::ReferenceMode::kRandom;
  p.num_references = static_cast<int>(s.Int("num_references", p.num_references, 1, 1000));
  const std::string vel =
      s.Choice("static_velocity", std::string(policy::StaticVelocityName(p.static_velocity)),
               {"zero", "relative", "direction"});
  p.static_velocity = vel == "zero"       ? policy::StaticVelocity::kZero
                      : vel == "relative" ? policy::StaticVelocity::kRelative
                                          : policy::StaticVelocity::kDirection;
  p.static_velocity_scale =
      s.Real("static_velocity_scale", p.static_velocity_scale, 0.0, 1e6, /*max_exclusive=*/false);
  if (p.static_velocity_scale <= 0) s.Fail("static_velocity_scale", "must be > 0", "0");
  if (p.static_velocity == policy::StaticVelocity::kZero && p.static_velocity_scale != 1.0) {
    std::ostringstream value;
    value << p.static_velocity_scale;
    s.Fail("static_velocity_scale",
           "applies to static_velocity relative or direction; must be 1 with zero", value.str());
  }
  p.authors_compat = s.Bool("authors_compat", p.authors_compat);
  p.fold_head = s.Bool("fold_head", p.fold_head);
  YamlSection c = s.Child("cem");
  p.cem.samples = static_cast<int>(c.Int("samples", p.cem.samples, 2, 100000));
  p.cem.elites = static_cast<int>(c.Int("elites", p.cem.elites, 2, 100000));
  if (p.cem.elites > p.cem.samples) {
    c.Fail("elites", "must be <= policy.cem.samples (" + std::to_string(p.cem.samples) + ")",
           std::to_string(p.cem.elites));
  }
  p.cem.iterations = static_cast<int>(c.Int("iterations", p.cem.iterations, 1, 1000));
  p.cem.init_std = c.Real("init_std", p.cem.init_std, 1e-9, 1e3);
  p.cem.explore_std = c.Real("explore_std", p.cem.explore_std, 0.0, 10.0);
  const std::string squash = c.Choice("squash", "box", {"box", "disk"});
  p.cem.squash = squash == "box" ? policy::CemSquash::kBox : policy::CemSquash::kDisk;
  p.nearest_frame = c.Choice("frame", "axes", {"axes", "nearest"}) == "nearest";
  c.RejectUnknownKeys();
  s.RejectUnknownKeys();
  return p;
}

LearnerSection ReadLearner(YamlSection s) {
  LearnerSection l;
  l.algorithm = s.Choice("algorithm", l.algorithm, {"comix", "covdn", "facmac", "maddpg", "iddpg"});
  auto& c = l.comix;
  c.mixer = l.algorithm == "covdn" ? learner::MixerKind::kVdn : learner::MixerKind::kQmix;
  l.batch_size = static_cast<int>(s.Int("batch_size", l.batch_size, 1, 100000));
  l.buffer_size = static_cast<int>(s.Int("buffer_size", l.buffer_size, 1, 10000000));
  if (l.batch_size > l.buffer_size) {
    s.Fail("batch_size", "must be <= learner.buffer_size (" + std::to_string(l.buffer_size) + ")",
           std::to_string(l.batch_size));
  }
  c.lr = s.Real("lr", c.lr, 1e-12, 10.0);
  c.adam_eps = s.Real("adam_eps", c.adam_eps, 1e-12, 10.0);
  c.gamma = s.Real("gamma", c.gamma, 0.0, 1.0);
  c.grad_clip = s.Real("grad_clip", c.grad_clip, 1e-9, 1e9);
  c.target_update = s.Choice("target_update", "soft", {"soft", "hard"}) == "soft"
                        ? learner::TargetUpdate::kSoft
                        : learner::TargetUpdate::kHard;
  c.tau = s.Real("tau", c.tau, 1e-9, 1.0);
  c.target_update_interval =
      static_cast<int>(s.Int("target_update_interval", c.target_update_interval, 1, 100000000));
  c.mixer_embed = static_cast<int>(s.Int("mixer_embed", c.mixer_embed, 1, 4096));
  c.fused_targets = s.Bool("fused_targets", c.fused_targets);
  auto& ac = l.actor_critic;
  ac.kind = l.algorithm == "maddpg"  ? learner::ActorCriticKind::kMaddpg
            : l.algorithm == "iddpg" ? learner::ActorCriticKind::kIddpg
                                     : learner::ActorCriticKind::kFacmac;
  ac.actor_lr = c.lr;
  ac.critic_lr = s.Real("critic_lr", ac.critic_lr, 1e-12, 10.0);
  ac.action_reg = s.Real("action_reg", ac.action_reg, 0.0, 1e6);
  ac.adam_eps = c.adam_eps;
  ac.gamma = c.gamma;
  ac.grad_clip = c.grad_clip;
  ac.target_update = c.target_update;
  ac.tau = c.tau;
  ac.target_update_interval = c.target_update_interval;
  ac.mixer_embed = c.mixer_embed;
  l.t_max = s.Int("t_max", l.t_max, 1, int64_t{1} << 40);
  l.eval_interval = s.Int("eval_interval", l.eval_interval, 1, int64_t{1} << 40);
  l.eval_episodes = static_cast<int>(s.Int("eval_episodes", l.eval_episodes, 0, 100000));
  l.checkpoint_interval = s.Int("checkpoint_interval", l.checkpoint_interval, 1, int64_t{1} << 40);
  l.threads = static_cast<int>(s.Int("threads", l.threads, 1, 256));
  s.RejectUnknownKeys();
  return l;
}

RuntimeSection ReadRuntime(YamlSection s) {
  RuntimeSection r;
  r.ns = s.String("namespace", r.ns);
  try {
    if (!r.ns.empty()) TopicName(r.ns, "x");
  } catch (const std::invalid_argument&) {
    s.Fail("namespace", "letters, digits, '_' and single inner '/' only", r.ns);
  }
  r.step_timeout_ms = static_cast<int>(s.Int("step_timeout_ms", r.step_timeout_ms, 1, 600000));
  r.weights_interval = static_cast<int>(s.Int("weights_interval", r.weights_interval, 1, 1000000));
  r.max_episode_lag = static_cast<int>(s.Int("max_episode_lag", r.max_episode_lag, 0, 1000000));
  r.ros_graph = s.Bool("ros_graph", r.ros_graph);
  r.step_hz = s.Real("step_hz", r.step_hz, 0.0, 100000.0);
  s.RejectUnknownKeys();
  return r;
}

}  // namespace

bool LearnerSection::actor_critic_algorithm() const {
  return algorithm == "facmac" || algorithm == "maddpg" || algorithm == "iddpg";
}

std::string_view NetworkKindName(NetworkKind k) {
  switch (k) {
    case NetworkKind::kRdhNet:
      return "rdhnet";
    case NetworkKind::kMlp:
      return "mlp";
    case NetworkKind::kHpn:
      return "hpn";
  }
  return "unknown";
}

RunConfig ParseRunConfig(const std::string& yaml_text, const std::string& source,
                         const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": not valid YAML (line " + std::to_string(e.mark.line + 1) +
                      "): " + e.msg);
  }
  RejectDuplicateKeys(yaml_text, source);
  if (root.IsNull()) {
    // An empty preset would train on every default without a word: say so instead.
    throw ConfigError(source +
                      ": the configuration is empty; give a preset (config/*.yaml), or "
                      "write {} to train on every default");
  }
  ApplyOverrides(root, overrides);
  YamlSection top(root, source, "");
  RunConfig c;
  c.source = source;
  c.seed = static_cast<uint64_t>(top.Int("seed", 0, 0, std::numeric_limits<int64_t>::max()));
  c.env = ReadSim(top.Child("sim"), c.seed);
  c.policy = ReadPolicy(top.Child("policy"));
  c.learner = ReadLearner(top.Child("learner"));
  c.runtime = ReadRuntime(top.Child("runtime"));
  c.learner.comix.cem = c.policy.cem;
  c.learner.comix.nearest_frame = c.policy.nearest_frame;
  if (c.learner.actor_critic_algorithm() && c.policy.network != NetworkKind::kMlp) {
    throw ConfigError(source + ": policy.network must be mlp for learner.algorithm " +
                      c.learner.algorithm +
                      " (its actor is an MLP, README \"Algorithms and presets\"), got " +
                      std::string(NetworkKindName(c.policy.network)));
  }
  top.RejectUnknownKeys();
  try {
    c.env.Validate();
    sim::MakeScenario(c.env.scenario, c.env.params);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(source + ": " + e.what());
  }
  return c;
}

RunConfig LoadRunConfig(const std::string& path, const std::vector<std::string>& overrides) {
  RequireReadableFile(path, "configuration file");
  std::ifstream in(path);
  if (!in) throw ConfigError("configuration file " + path + ": cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  return ParseRunConfig(text.str(), path, overrides);
}

sim::EnvConfig EvaluationEnvConfig(const RunConfig& c) {
  sim::EnvConfig e = c.env;
  e.seed = seeds::EvaluationEnv(c.seed);
  return e;
}

std::string ToYaml(const RunConfig& c) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "seed" << YAML::Value << c.seed;
  out << YAML::Key << "sim" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "scenario" << YAML::Value << c.env.scenario;
  const auto& info = sim::FindScenario(c.env.scenario);
  for (const auto& p : info.params) {
    if (p == "num_agents") out << YAML::Key << p << YAML::Value << c.env.params.num_agents;
    if (p == "num_prey") out << YAML::Key << p << YAML::Value << c.env.params.num_prey;
    if (p == "num_obstacles") out << YAML::Key << p << YAML::Value << c.env.params.num_obstacles;
    if (p == "reward") {
      out << YAML::Key << p << YAML::Value
          << std::string(sim::NavigationRewardName(c.env.params.reward));
    }
  }
  out << YAML::Key << "episode_limit" << YAML::Value << c.env.episode_limit;
  out << YAML::Key << "frame" << YAML::Value << std::string(sim::ObservationFrameName(c.env.frame));
  out << YAML::Key << "rotate_world" << YAML::Value << c.env.rotate_world;
  out << YAML::Key << "physics" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "dt" << YAML::Value << c.env.physics.dt;
  out << YAML::Key << "damping" << YAML::Value << c.env.physics.damping;
  out << YAML::Key << "contact_force" << YAML::Value << c.env.physics.contact_force;
  out << YAML::Key << "contact_margin" << YAML::Value << c.env.physics.contact_margin;
  out << YAML::EndMap << YAML::EndMap;
  const PolicySection& p = c.policy;
  out << YAML::Key << "policy" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "network" << YAML::Value << std::string(NetworkKindName(p.network));
  out << YAML::Key << "references" << YAML::Value
      << std::string(policy::ReferenceModeName(p.references));
  out << YAML::Key << "num_references" << YAML::Value << p.num_references;
  out << YAML::Key << "static_velocity" << YAML::Value
      << std::string(policy::StaticVelocityName(p.static_velocity));
  out << YAML::Key << "static_velocity_scale" << YAML::Value << p.static_velocity_scale;
  out << YAML::Key << "authors_compat" << YAML::Value << p.authors_compat;
  out << YAML::Key << "fold_head" << YAML::Value << p.fold_head;
  out << YAML::Key << "cem" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "samples" << YAML::Value << p.cem.samples;
  out << YAML::Key << "elites" << YAML::Value << p.cem.elites;
  out << YAML::Key << "iterations" << YAML::Value << p.cem.iterations;
  out << YAML::Key << "init_std" << YAML::Value << p.cem.init_std;
  out << YAML::Key << "explore_std" << YAML::Value << p.cem.explore_std;
  out << YAML::Key << "squash" << YAML::Value
      << (p.cem.squash == policy::CemSquash::kBox ? "box" : "disk");
  out << YAML::Key << "frame" << YAML::Value << (p.nearest_frame ? "nearest" : "axes");
  out << YAML::EndMap << YAML::EndMap;
  const LearnerSection& l = c.learner;
  out << YAML::Key << "learner" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "algorithm" << YAML::Value << l.algorithm;
  out << YAML::Key << "batch_size" << YAML::Value << l.batch_size;
  out << YAML::Key << "buffer_size" << YAML::Value << l.buffer_size;
  out << YAML::Key << "lr" << YAML::Value << l.comix.lr;
  out << YAML::Key << "adam_eps" << YAML::Value << l.comix.adam_eps;
  out << YAML::Key << "gamma" << YAML::Value << l.comix.gamma;
  out << YAML::Key << "grad_clip" << YAML::Value << l.comix.grad_clip;
  out << YAML::Key << "target_update" << YAML::Value
      << (l.comix.target_update == learner::TargetUpdate::kSoft ? "soft" : "hard");
  out << YAML::Key << "tau" << YAML::Value << l.comix.tau;
  out << YAML::Key << "target_update_interval" << YAML::Value << l.comix.target_update_interval;
  out << YAML::Key << "mixer_embed" << YAML::Value << l.comix.mixer_embed;
  out << YAML::Key << "fused_targets" << YAML::Value << l.comix.fused_targets;
  out << YAML::Key << "critic_lr" << YAML::Value << l.actor_critic.critic_lr;
  out << YAML::Key << "action_reg" << YAML::Value << l.actor_critic.action_reg;
  out << YAML::Key << "t_max" << YAML::Value << l.t_max;
  out << YAML::Key << "eval_interval" << YAML::Value << l.eval_interval;
  out << YAML::Key << "eval_episodes" << YAML::Value << l.eval_episodes;
  out << YAML::Key << "checkpoint_interval" << YAML::Value << l.checkpoint_interval;
  out << YAML::Key << "threads" << YAML::Value << l.threads;
  out << YAML::EndMap;
  const RuntimeSection& r = c.runtime;
  out << YAML::Key << "runtime" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "namespace" << YAML::Value << r.ns;
  out << YAML::Key << "step_timeout_ms" << YAML::Value << r.step_timeout_ms;
  out << YAML::Key << "weights_interval" << YAML::Value << r.weights_interval;
  out << YAML::Key << "max_episode_lag" << YAML::Value << r.max_episode_lag;
  out << YAML::Key << "ros_graph" << YAML::Value << r.ros_graph;
  out << YAML::Key << "step_hz" << YAML::Value << r.step_hz;
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace rdh::nodes
