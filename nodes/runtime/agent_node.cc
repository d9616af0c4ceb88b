#include "nodes/runtime/agent_node.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <thread>

#include "nodes/run/agent_factory.h"
#include "nodes/run/checkpoint.h"
#include "nodes/run/seeds.h"
#include "nodes/runtime/messages.h"
#include "policy/weights.h"

namespace rdh::nodes {
namespace {

PolicyLayout LayoutOf(const RunConfig& c) { return MakePolicyLayout(sim::Env(c.env)); }

}  // namespace

std::string ProcessEnclave(std::span<const int> agents) {
  std::vector<int> sorted(agents.begin(), agents.end());
  std::sort(sorted.begin(), sorted.end());
  if (sorted.size() == 1) return "/rdh/" + Topics::Agent(sorted[0]);
  std::string name = "/rdh/agents";
  if (sorted.back() - sorted.front() + 1 == static_cast<int>(sorted.size())) {
    name.append("_").append(std::to_string(sorted.front()));
    name.append("-").append(std::to_string(sorted.back()));
    return name;
  }
  for (int a : sorted) name.append("_").append(std::to_string(a));
  return name;
}

AgentNode::AgentNode(const RunConfig& config, const AgentNodeOptions& options)
    : config_(config),
      options_(options),
      topics_{config.runtime.ns},
      layout_(LayoutOf(config)),
      builder_(layout_, 1),
      cem_(config.policy.cem, seeds::AgentActing(config.seed, options.agent)),
      participant_(Topics::Agent(options.agent), dds::DomainFromEnvironment(), options.enclave),
      guard_(participant_, topics_, {Topics::Agent(options.agent)}),
      observations_(participant_, topics_.Observation(options.agent), dds::Profile::kLockstep),
      weights_(participant_, topics_.Weights(), dds::Profile::kWeights),
      status_(participant_, topics_, Topics::Agent(options.agent)),
      assembler_("") {
  if (options.agent < 0 || options.agent >= layout_.num_agents) {
    throw ConfigError("--agent " + std::to_string(options.agent) + ": the task has agents 0.." +
                      std::to_string(layout_.num_agents - 1));
  }
  torch::set_num_threads(1);
  const policy::PolicyFactory make = MakePolicyFactory(config, layout_);
  net_ = options.model.empty() ? make() : LoadRunPolicy(config, options.model);
  spare_ = make();
  architecture_ = net_->Architecture();
  assembler_ = WeightsAssembler(architecture_);
  for (auto* n : {net_.get(), spare_.get()}) {
    n->module().eval();
    n->set_fused(options.fused);
    seeds::SeedReferences(*n, seeds::References(config.seed, options.agent));
  }
  flat_.assign(layout_.flat_dim, 0.0f);
  if (config.runtime.ros_graph) {
    participant_.AnnounceNode(NodeNamespace(config.runtime.ns), Topics::Agent(options.agent));
  }
  status_.SetState("waiting_for_weights");
  if (!options.model.empty()) {
    version_ = 0;
    status_.SetState(node_state::kReady);
  }
}

void AgentNode::OpenActions() {
  // The simulator counts an agent joined once the agent's action writer is alive and its own
  // observation writer has matched the agent's reader. That is its side of the match: the
  // agent's reader can match the writer later (with DDS Security its data keys can reach the
  // agent after the agent's reached the simulator), and a volatile reader drops what was
  // written before it matched, so the first observation was lost now and then. The agent opens
  // its action writer only once it holds weights and its reader has a live observation writer:
  // both sides have matched by the time the simulator sees it.
  if (actions_ || !version_ || observations_.AliveWriters() == 0) return;
  actions_.emplace(participant_, topics_.Action(options_.agent), dds::Profile::kLockstep);
  // The simulator's action reader, or a robot's controller, matches a new writer within
  // milliseconds on a LAN: give it that long before the first answer, at most 0.5 s.
  for (int i = 0; i < 50 && actions_->Matched() == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

bool AgentNode::Install(uint64_t version, const std::vector<uint8_t>& blob) {
  try {
    policy::LoadWeights(spare_->module(), architecture_,
                        blob);  // verifies everything before writing
  } catch (const policy::WeightsError& e) {
    assembler_.Reject(e.what());
    NodeLog(Topics::Agent(options_.agent), "rejected weights v%llu: %s",
            static_cast<unsigned long long>(version), e.what());
    return false;
  }
  spare_->fused(cem_);      // repack the fused path's weights now rather than on the next action
  std::swap(net_, spare_);  // between steps: the next observation sees the new network whole
  version_ = version;
  return true;
}

void AgentNode::TakeWeights() {
  if (!options_.model.empty()) {
    weights_.Take([](const msg::PolicyWeights&) {});  // a fixed model ignores the learner
    return;
  }
  const uint64_t rejected_before = assembler_.rejected();
  std::optional<WeightsAssembler::Complete> latest;  // the last blob completed in this batch
  weights_.Take([&](const msg::PolicyWeights& m) {
    ++received_;
    ++chunks_received_;
    if (auto done = assembler_.Add(m, latest ? latest->version : version_))
      latest = std::move(done);
  });
  if (assembler_.rejected() > rejected_before && !assembler_.last_error().empty()) {
    NodeLog(Topics::Agent(options_.agent), "rejected weights: %s", assembler_.last_error().c_str());
  }
  if (!latest || !Install(latest->version, latest->blob)) {
    if (assembler_.rejected() > rejected_before) UpdateStatus();
    return;
  }
  if (status_.state() != node_state::kReady) {
    NodeLog(Topics::Agent(options_.agent), "ready with weights v%llu",
            static_cast<unsigned long long>(*version_));
  }
  status_.SetState(node_state::kReady);
  UpdateStatus();
}

void AgentNode::Act(const msg::Observation& o) {
  const std::string refused = CheckObservation(o, options_.agent, layout_, flat_.size());
  if (!refused.empty()) {
    ++rejected_;
    NodeLog(Topics::Agent(options_.agent),
            "rejected an observation (agent %u, %u entities, %u flat values): %s", o.agent,
            o.others._length, o.flat._length, refused.c_str());
    UpdateStatus();
    return;
  }
  FromMessage(o, obs_, flat_);
  const double start = MonotonicSeconds();
  builder_.Set(0, obs_, flat_, options_.agent);

  torch::NoGradGuard no_grad;
  torch::Tensor a = net_->Greedy(builder_.Batch(1), cem_);
  if (!o.test) a = cem_.Explore(a);
  a = a.contiguous();
  msg::Action m{};
  m.agent = static_cast<uint32_t>(options_.agent);
  m.episode = o.episode;
  m.step = o.step;
  m.policy_version = *version_;
  m.force[0] = a.data_ptr<float>()[0];
  m.force[1] = a.data_ptr<float>()[1];
  actions_->Write(m);
  ++acted_;
  act_seconds_ += MonotonicSeconds() - start;
}

void AgentNode::TakeObservations() {
  // Answer only the newest observation: older ones belong to steps the simulator has closed.
  std::optional<msg::Observation> newest;
  std::vector<msg::ObservedEntity> others;
  std::vector<float> pos, flat;
  observations_.Take([&](const msg::Observation& o) {
    ++received_;
    newest = o;
    others.assign(o.others._buffer, o.others._buffer + o.others._length);
    pos.assign(o.own_position._buffer, o.own_position._buffer + o.own_position._length);
    flat.assign(o.flat._buffer, o.flat._buffer + o.flat._length);
  });
  if (!newest || !version_) return;  // no weights yet: the simulator does not wait for us
  OpenActions();                     // an observation came: its writer is alive by now
  if (!actions_) return;
  dds::Borrow(newest->others, others);
  dds::Borrow(newest->own_position, pos);
  dds::Borrow(newest->flat, flat);
  Act(*newest);
}

void AgentNode::UpdateStatus() {
  msg::NodeStatus& s = status_.status();
  s.policy_version = version_.value_or(0);
  s.received = received_;
  s.rejected = rejected();
  s.env_steps = acted_;
  status_.Publish();
}

void AgentNode::Attach(dds::WaitSet& waitset) {
  waitset.Attach(observations_.handle());
  waitset.Attach(weights_.handle());
}

void AgentNode::Start() {
  guard_.WaitSettled();  // one run per namespace: exit 2 beside a live one
  NodeLog(Topics::Agent(options_.agent), "%s on %s; %s; greedy actions %s", architecture_.c_str(),
          topics_.Observation(options_.agent).c_str(),
          version_ ? "model file loaded" : "waiting for weights",
          net_->fused(cem_) ? "fused (policy/fused_rdhnet.h, fused_mlp.h)" : "through LibTorch");
  last_waiting_log_ = MonotonicSeconds();
}

void AgentNode::Poll() {
  TakeWeights();
  OpenActions();
  TakeObservations();
  status_.Tick();
  if (!version_ && MonotonicSeconds() - last_waiting_log_ > 10.0) {  // say what is missing
    const std::string pending = assembler_.Pending();
    NodeLog(Topics::Agent(options_.agent),
            "still waiting for weights on %s (%llu chunks received%s%s)", topics_.Weights().c_str(),
            static_cast<unsigned long long>(chunks_received_),
            pending.empty() ? "" : "; incomplete ", pending.c_str());
    last_waiting_log_ = MonotonicSeconds();
  }
}

void AgentNode::Finish() {
  status_.SetState(node_state::kStopping);
  NodeLog(Topics::Agent(options_.agent),
          "stopped: %llu actions, weights v%llu, %llu messages rejected, %.3f ms per action",
          static_cast<unsigned long long>(acted_),
          static_cast<unsigned long long>(version_.value_or(0)),
          static_cast<unsigned long long>(rejected()), acted_ ? 1e3 * act_seconds_ / acted_ : 0.0);
}

void RunAgents(std::span<AgentNode* const> agents) {
  dds::WaitSet waitset;
  for (AgentNode* a : agents) {
    a->Attach(waitset);
    a->Start();
  }
  while (!StopRequested()) {
    waitset.Wait(std::chrono::milliseconds(100));
    for (AgentNode* a : agents) a->Poll();
  }
  for (AgentNode* a : agents) a->Finish();
}

}  // namespace rdh::nodes
