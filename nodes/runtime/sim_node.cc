#include "nodes/runtime/sim_node.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "nodes/base/stats.h"
#include "nodes/run/training_loop.h"
#include "nodes/runtime/messages.h"

namespace rdh::nodes {
namespace {

constexpr auto kSlice = std::chrono::milliseconds(50);
// [s] the longest wait for an agent's first action after it joins (CollectActions).
constexpr double kFirstActionSeconds = 5.0;
// How long an agent's first observation after it joined goes unanswered before it is sent again.
constexpr double kFirstObservationResend = 0.5;

}  // namespace

SimNode::SimNode(const RunConfig& config, const SimNodeOptions& options)
    : config_(config),
      options_(options),
      topics_{config.runtime.ns},
      env_(config.env),
      eval_env_(EvaluationEnvConfig(config)),
      n_(env_.num_agents()),
      send_absolute_(config.policy.network != NetworkKind::kRdhNet),
      participant_("sim", dds::DomainFromEnvironment()),
      guard_(participant_, topics_, {"sim"}),
      actions_waitset_(participant_),
      world_(participant_, topics_.WorldState(), dds::Profile::kSensorData),
      transitions_(participant_, topics_.Transitions(), dds::Profile::kLossless),
      episodes_(participant_, topics_.Episodes(), dds::Profile::kSensorData),
      // Latched: a learner restarted while the simulator evaluated still gets the evaluation.
      evaluations_(participant_, topics_.Evaluation(), dds::Profile::kLatched),
      learner_status_(participant_, topics_.Status("learner"), dds::Profile::kLatched),
      status_(participant_, topics_, "sim"),
      actions_(n_),
      got_(n_),
      versions_(n_),
      missed_now_(n_) {
  agents_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    agents_[i].observation = dds::Writer<msg::Observation>(participant_, topics_.Observation(i),
                                                           dds::Profile::kLockstep);
    agents_[i].action =
        dds::Reader<msg::Action>(participant_, topics_.Action(i), dds::Profile::kLockstep);
    actions_waitset_.Attach(agents_[i].action.handle());
  }
  const int e = env_.num_entities() - 1;
  state_.resize(env_.state_dim());
  entity_pos_.resize(size_t(n_) * e * 2);
  entity_vel_.resize(size_t(n_) * e * 2);
  own_vel_.resize(size_t(n_) * 2);
  own_pos_.resize(size_t(n_) * 2);
  flat_.resize(size_t(n_) * env_.flat_obs_dim());
  slot_actions_.resize(size_t(n_) * 2);
  entities_.resize(env_.num_entities());
  if (config.runtime.ros_graph) participant_.AnnounceNode(NodeNamespace(config.runtime.ns), "sim");
  status_.Publish();
}

bool SimNode::Live(int i) {
  // An agent creates its action writer once it holds weights: alive writer + matched observation
  // reader means it can answer. Liveliness (1 s lease) drops a killed agent.
  AgentLink& a = agents_[i];
  const bool live = a.action.AliveWriters() > 0 && a.observation.Matched() > 0;
  if (live != a.live) {
    NodeLog("sim", "%s %s", Topics::Agent(i).c_str(),
            live ? "joined" : "lost (its steps get a zero force)");
    a.live = live;
    a.warm = false;
    a.resent = false;
  }
  return live;
}

bool SimNode::WaitForAgents() {
  double last_log = MonotonicSeconds();
  for (;;) {
    int live = 0;
    for (int i = 0; i < n_; ++i) live += Live(i);
    if (live == n_) return true;
    if (StopRequested()) return false;
    if (MonotonicSeconds() - last_log > 5.0) {
      NodeLog("sim", "waiting for agents: %d of %d ready", live, n_);
      last_log = MonotonicSeconds();
    }
    status_.Tick();
    std::this_thread::sleep_for(kSlice);
  }
}

void SimNode::ReadLearnerStatus() {
  learner_status_.Take([&](const msg::NodeStatus& s) {
    learner_ = s;
    learner_state_ = s.state ? s.state : "";
    learner_.node = learner_.state = nullptr;  // the loan's strings are gone after Take
    learner_seen_ = true;
    learner_started_ = MonotonicSeconds() - s.uptime;
  });
}

int64_t SimNode::UnacknowledgedSteps() const {
  int64_t steps = 0;
  for (const SentEpisode& e : sent_) {
    if (static_cast<int64_t>(e.id) <= learner_.episode) continue;
    for (const SentSlot& slot : e.slots) steps += slot.last ? 0 : 1;
  }
  return steps;
}

int64_t SimNode::UnfinishedSteps() const {
  // A training episode cut short is the last one kept, without its last observation.
  if (sent_.empty() || sent_.back().slots.back().last) return 0;
  return static_cast<int64_t>(sent_.back().slots.size());
}

bool SimNode::WaitForLearner(bool at_start) {
  double last_log = MonotonicSeconds();
  for (;;) {
    ReadLearnerStatus();
    const bool alive =
        learner_seen_ && learner_status_.AliveWriters() > 0 &&
        (learner_state_ == node_state::kReady || learner_state_ == node_state::kRunning);
    TrackLearner(alive);
    // A fresh learner reports episode -1: it has nothing of ours to catch up on (a resumed one
    // reports the last episode its journal holds).
    const bool caught_up =
        learner_.episode < 0 ||
        learner_.episode >= last_train_episode_ - config_.runtime.max_episode_lag;
    if (alive && (at_start || caught_up)) return true;
    if (StopRequested()) return false;
    if (MonotonicSeconds() - last_log > 5.0) {
      NodeLog("sim", "waiting for the learner (%s)", alive ? "training" : "not running");
      last_log = MonotonicSeconds();
    }
    status_.Tick();
    for (int i = 0; i < n_; ++i) Live(i);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void SimNode::ObserveAgent(sim::Env& env, int i) {
  const size_t e = env.num_entities() - 1, d = env.flat_obs_dim();
  env.Observe(i, &obs_scratch_);
  env.FlatObservation(i, std::span<float>(flat_.data() + i * d, d));
  for (size_t j = 0; j < e; ++j) {
    const sim::ObservedEntity& o = obs_scratch_.others[j];
    const size_t k = (i * e + j) * 2;
    entity_pos_[k] = static_cast<float>(o.pos.x());
    entity_pos_[k + 1] = static_cast<float>(o.pos.y());
    entity_vel_[k] = static_cast<float>(o.vel.x());
    entity_vel_[k + 1] = static_cast<float>(o.vel.y());
  }
  own_vel_[2 * i] = static_cast<float>(obs_scratch_.own_vel.x());
  own_vel_[2 * i + 1] = static_cast<float>(obs_scratch_.own_vel.y());
  own_pos_[2 * i] = static_cast<float>(obs_scratch_.own_pos.x());
  own_pos_[2 * i + 1] = static_cast<float>(obs_scratch_.own_pos.y());
}

void SimNode::ObserveAll(sim::Env& env) {
  env.State(state_);
  for (int i = 0; i < n_; ++i) ObserveAgent(env, i);
}

void SimNode::PublishObservation(int agent, uint32_t step, bool test) {
  ToMessage(obs_scratch_, others_);
  msg::Observation m{};
  m.episode = episode_;
  m.step = step;
  m.test = test;
  m.agent = static_cast<uint32_t>(agent);
  m.own_velocity[0] = own_vel_[2 * agent];
  m.own_velocity[1] = own_vel_[2 * agent + 1];
  dds::Borrow(m.others, others_);
  if (send_absolute_) {
    const size_t d = env_.flat_obs_dim();
    m.own_position._buffer = own_pos_.data() + 2 * agent;
    m.own_position._length = m.own_position._maximum = 2;
    m.flat._buffer = flat_.data() + agent * d;
    m.flat._length = m.flat._maximum = static_cast<uint32_t>(d);
  }
  agents_[agent].observation.Write(m);
}

void SimNode::PublishSlot(uint32_t step, bool last, double reward, bool terminal) {
  // Built in the retained episode, and written from there.
  if (sent_.empty() || sent_.back().id != episode_) {
    sent_.push_back(SentEpisode{episode_, MonotonicSeconds(), {}});
  }
  SentSlot& s = sent_.back().slots.emplace_back();
  s.episode = episode_;
  s.step = step;
  s.last = last;
  s.reward = reward;
  s.terminal = terminal;
  s.state = state_;
  s.entity_pos = entity_pos_;
  s.entity_vel = entity_vel_;
  s.own_vel = own_vel_;
  s.own_pos = own_pos_;
  s.flat = flat_;
  if (!last) {
    s.actions = slot_actions_;
    s.versions = versions_;
    s.missed = missed_now_;
  }
  WriteSlot(s);
  // The simulator runs at most max_episode_lag episodes ahead, so this holds lag + 2 episodes
  // unless a learner stops acknowledging while still reported alive.
  const size_t keep =
      std::min<size_t>(static_cast<size_t>(config_.runtime.max_episode_lag) + 2, 64);
  while (sent_.size() > keep) {
    sent_.pop_front();
    ++unretained_;
  }
}

void SimNode::WriteSlot(const SentSlot& s) {
  msg::Transition m{};
  m.episode = s.episode;
  m.step = s.step;
  m.last = s.last;
  dds::Borrow(m.state, s.state);
  dds::Borrow(m.entity_pos, s.entity_pos);
  dds::Borrow(m.entity_vel, s.entity_vel);
  dds::Borrow(m.own_vel, s.own_vel);
  dds::Borrow(m.own_pos, s.own_pos);
  dds::Borrow(m.flat, s.flat);
  dds::Borrow(m.actions, s.actions);
  dds::Borrow(m.versions, s.versions);
  dds::Borrow(m.missed, s.missed);
  m.reward = s.reward;
  m.terminal = s.terminal;
  transitions_.Write(m);
}

void SimNode::TrackLearner(bool alive) {
  while (!sent_.empty() && static_cast<int64_t>(sent_.front().id) <= learner_.episode) {
    sent_.pop_front();
  }
  // A learner that has accepted nothing yet reports ready (then running). If it started after
  // episodes it has not acknowledged were sent, it is a restarted learner: it holds what its
  // predecessor journalled, and what that one never got went to a reader that died. Send those
  // again, once a second until it takes some (a copy that reaches a reader not matched yet is
  // lost; one that arrives twice is ignored, EpisodeAssembler::Add).
  if (!alive || learner_state_ != node_state::kReady) return;
  if (MonotonicSeconds() - last_catch_up_ < 1.0) return;
  int episodes = 0;
  size_t slots = 0;
  for (const SentEpisode& e : sent_) {
    if (e.sent_at >= learner_started_) break;
    for (const SentSlot& slot : e.slots) WriteSlot(slot);
    slots += e.slots.size();
    ++episodes;
  }
  if (episodes == 0) return;
  last_catch_up_ = MonotonicSeconds();
  episodes_sent_again_ += episodes;
  NodeLog("sim", "the learner restarted at episode %lld: sent again %d episodes (%zu transitions)",
          static_cast<long long>(learner_.episode), episodes, slots);
}

void SimNode::CollectActions(sim::Env& env, uint32_t step, bool test) {
  std::fill(got_.begin(), got_.end(), false);
  const double start = MonotonicSeconds(), timeout = config_.runtime.step_timeout_ms / 1000.0;
  // An agent's first action after it joins may take longer than the step timeout: its first
  // inference warms LibTorch up.
  const auto deadline = [&](int i) {
    return start + (agents_[i].warm ? timeout : std::max(timeout, kFirstActionSeconds));
  };
  // "Joined" is what this side sees: the agent's action writer alive and our observation writer
  // matched to its reader. The agent's reader may match us later, DDS Security's data keys
  // reaching it after ours reached us; a volatile reader drops what was written before it
  // matched, so that first observation never arrives (measured: a step-0 miss in 2 of 20 secure
  // runs). Until the agent first answers, its observation is sent again; the world has not
  // moved, and an answer to a copy already answered is stale and ignored.
  std::vector<double> sent(n_, start);
  for (;;) {
    int pending = 0;
    double until = start;
    for (int i = 0; i < n_; ++i) {
      agents_[i].action.Take([&](const msg::Action& a) {
        ++received_;
        if (const std::string refused = CheckAction(a, i); !refused.empty()) {
          ++rejected_;
          NodeLog("sim", "rejected an action on %s (agent %u, force %g %g): %s",
                  agents_[i].action.topic().c_str(), a.agent, a.force[0], a.force[1],
                  refused.c_str());
          return;
        }
        if (a.episode != episode_ || a.step != step) {
          ++stale_;  // late answer to an earlier step
          return;
        }
        actions_[i] = sim::Vec2(a.force[0], a.force[1]);
        versions_[i] = a.policy_version;
        got_[i] = true;
        agents_[i].warm = true;
      });
      if (!got_[i] && agents_[i].live && MonotonicSeconds() < deadline(i)) {
        ++pending;
        until = std::max(until, deadline(i));
        if (!agents_[i].warm && MonotonicSeconds() - sent[i] >= kFirstObservationResend) {
          ObserveAgent(env, i);
          PublishObservation(i, step, test);
          sent[i] = MonotonicSeconds();
          ++resent_;
          if (!agents_[i].resent) {  // once per join: an agent that never answers is not spam
            NodeLog("sim",
                    "%s has not answered its first observation (episode %u step %u) in %.1f s: "
                    "sent it again (until it answers)",
                    Topics::Agent(i).c_str(), episode_, step, kFirstObservationResend);
            agents_[i].resent = true;
          }
        }
      }
    }
    const double left = until - MonotonicSeconds();
    if (pending == 0 || left <= 0 || StopRequested()) break;
    actions_waitset_.Wait(std::min(kSlice, std::chrono::milliseconds(1 + int64_t(left * 1000))));
    for (int i = 0; i < n_; ++i) {
      if (!got_[i] && agents_[i].live) Live(i);  // a killed agent stops being waited for
    }
  }
  for (int i = 0; i < n_; ++i) {
    missed_now_[i] = !got_[i];
    if (!got_[i]) {
      actions_[i] = sim::Vec2::Zero();
      versions_[i] = 0;
      ++missed_;
      if (agents_[i].live) {
        NodeLog("sim", "%s missed the deadline of episode %u step %u", Topics::Agent(i).c_str(),
                episode_, step);
        // Joined but silent (rejecting every observation, say): the long first wait is spent
        // once, not at every step.
        agents_[i].warm = true;
      }
    }
  }
}

void SimNode::PublishWorld(const sim::Env& env, bool test, double reward, double ret) {
  const sim::World& w = env.world();
  for (int k = 0; k < env.num_entities(); ++k) {
    const sim::EntityState& st = w.state(k);
    entities_[k] = {static_cast<uint8_t>(w.def(k).kind),
                    st.pos.x(),
                    st.pos.y(),
                    st.vel.x(),
                    st.vel.y(),
                    w.def(k).radius};
  }
  msg::WorldState m{};
  m.episode = episode_;
  m.step = static_cast<uint32_t>(env.episode_step());
  m.test = test;
  m.reward = reward;
  m.episode_return = ret;
  dds::Borrow(m.entities, entities_);
  world_.Write(m);
}

double SimNode::RunEpisode(sim::Env& env, bool test) {
  env.Reset();
  double ret = 0;
  uint64_t missed_before = missed_;
  const uint32_t limit = static_cast<uint32_t>(env.config().episode_limit);
  for (uint32_t t = 0; t < limit && !StopRequested(); ++t) {
    if (config_.runtime.step_hz > 0) {  // a fixed step rate: never faster, never catching up
      const double now = MonotonicSeconds();
      if (now < next_step_)
        std::this_thread::sleep_for(std::chrono::duration<double>(next_step_ - now));
      next_step_ = std::max(next_step_, MonotonicSeconds()) + 1.0 / config_.runtime.step_hz;
    }
    const double t0 = MonotonicSeconds();
    for (int i = 0; i < n_; ++i) Live(i);
    // Each agent is observed once: its observation message and its rows of the transition.
    env.State(state_);
    for (int i = 0; i < n_; ++i) {
      ObserveAgent(env, i);
      PublishObservation(i, t, test);
    }
    const double t1 = MonotonicSeconds();
    CollectActions(env, t, test);
    wait_seconds_ += MonotonicSeconds() - t1;
    const sim::StepResult r = env.Step(actions_);
    ret += r.reward;
    if (!test) {
      for (int i = 0; i < n_; ++i) {  // the force applied (the world clamps to [-1, 1])
        slot_actions_[2 * i] = static_cast<float>(std::clamp(actions_[i].x(), -1.0, 1.0));
        slot_actions_[2 * i + 1] = static_cast<float>(std::clamp(actions_[i].y(), -1.0, 1.0));
      }
      PublishSlot(t, false, r.reward, r.terminal);
      ++env_steps_;
    }
    PublishWorld(env, test, r.reward, ret);
    status_.Tick();
    step_seconds_ += MonotonicSeconds() - t0;
    ++timed_steps_;
  }
  if (StopRequested()) return ret;
  if (!test) {
    ObserveAll(env);
    PublishSlot(limit, true, 0.0, false);
    last_train_episode_ = episode_;
    ++train_episodes_;
  }
  msg::EpisodeSummary s{};
  s.episode = episode_;
  s.test = test;
  s.episode_return = ret;
  s.env_steps = static_cast<uint64_t>(env_steps_);
  s.missed_actions = static_cast<uint32_t>(missed_ - missed_before);
  episodes_.Write(s);
  ++episode_;
  UpdateStatus();
  return ret;
}

void SimNode::Evaluate() {
  const int episodes =
      options_.evaluate_episodes > 0 ? options_.evaluate_episodes : config_.learner.eval_episodes;
  std::vector<double> returns;
  for (int e = 0; e < episodes && !StopRequested(); ++e)
    returns.push_back(RunEpisode(eval_env_, true));
  if (returns.empty() || StopRequested()) return;
  const MeanStd stats = MeanAndStd(returns);
  msg::Evaluation m{};
  m.env_steps = static_cast<uint64_t>(env_steps_);
  m.episodes = static_cast<uint64_t>(train_episodes_);
  m.mean = stats.mean;
  m.std = stats.std;
  dds::Borrow(m.returns, returns);
  evaluations_.Write(m);
  eval_mean_ = stats.mean;
  evaluated_at_ = env_steps_;
}

void SimNode::UpdateStatus() {
  msg::NodeStatus& s = status_.status();
  s.episode = static_cast<int64_t>(episode_) - 1;
  s.env_steps = static_cast<uint64_t>(env_steps_);
  s.received = received_;
  s.rejected = rejected_;
  s.missed = missed_;
  status_.Publish();
}

double SimNode::Run() {
  guard_.WaitSettled();  // one run per namespace: exit 2 beside a live one
  const bool train = options_.evaluate_episodes == 0;
  if (!WaitForAgents()) return NAN;
  if (train) {
    if (!WaitForLearner(/*at_start=*/true)) return NAN;
    if (learner_.env_steps > 0) {  // a resumed learner, or a restarted simulator: continue
      env_steps_ = static_cast<int64_t>(learner_.env_steps);
      train_episodes_ = env_steps_ / config_.env.episode_limit;
      // Episode ids go on from the learner's last one. An id that a lost simulator left
      // unfinished at the learner is filled again slot by slot (EpisodeAssembler::Add
      // overwrites), so no episode mixes the two.
      if (learner_.episode >= 0) episode_ = static_cast<uint32_t>(learner_.episode) + 1;
      NodeLog("sim", "continuing the learner's run at %lld env steps, episode %u",
              static_cast<long long>(env_steps_), episode_);
    }
    next_eval_ = FirstEvaluationFrom(env_steps_, config_.learner.eval_interval);
  }
  status_.SetState(node_state::kRunning);
  NodeLog("sim", "running: %d agents, %s", n_, train ? "training" : "evaluation");
  if (!train) {
    wait_seconds_ = step_seconds_ = 0;
    timed_steps_ = 0;
    Evaluate();
    if (timed_steps_ > 0) {
      std::printf(
          "%lld steps: %.1f env steps/s; per step %.3f ms, of which %.3f ms waiting for the "
          "agents' actions\n",
          static_cast<long long>(timed_steps_), timed_steps_ / step_seconds_,
          1e3 * step_seconds_ / timed_steps_, 1e3 * wait_seconds_ / timed_steps_);
    }
  } else {
    const LearnerSection& l = config_.learner;
    while (env_steps_ < l.t_max && !StopRequested()) {
      if (env_steps_ >= next_eval_) {
        Evaluate();
        next_eval_ += l.eval_interval;
      }
      if (!WaitForLearner(false)) break;
      RunEpisode(env_, false);
    }
    // The final test at t_max, also off the evaluation schedule, as the in-process trainer.
    if (env_steps_ >= l.t_max && evaluated_at_ != env_steps_ && !StopRequested()) Evaluate();
  }
  UpdateStatus();
  status_.SetState(StopRequested() ? node_state::kStopping : node_state::kDone);
  if (train && !StopRequested()) {
    // Stay until the learner has taken everything (it reports done), at most 60 s.
    AwaitLearnerState({node_state::kDone}, 60.0, /*until_stop=*/true);
  }
  // Stopped while training: what the learner never acknowledged, once it has said its last word
  // (its final status, or its writer gone; at most 5 s), so that env steps = the learner's
  // accepted env steps + these.
  std::string unacked;
  if (train && StopRequested()) {
    AwaitLearnerState({node_state::kStopping, node_state::kDone}, 5.0, /*until_stop=*/false);
    ReadLearnerStatus();
    unacked = "; " + std::to_string(UnacknowledgedSteps()) +
              " env steps not acknowledged by the learner (" + std::to_string(UnfinishedSteps()) +
              " of an unfinished episode)";
  }
  const std::string resent =
      resent_ ? "; " + std::to_string(resent_) + " first observations sent again" : "";
  const std::string again = episodes_sent_again_ ? "; " + std::to_string(episodes_sent_again_) +
                                                       " episodes sent again to a restarted learner"
                                                 : "";
  const std::string unretained =
      unretained_ ? "; " + std::to_string(unretained_) + " unacknowledged episodes not kept" : "";
  NodeLog("sim", "%s at %lld env steps; %llu missed actions, %llu rejected%s%s%s%s",
          StopRequested() ? "stopped" : "done", static_cast<long long>(env_steps_),
          static_cast<unsigned long long>(missed_), static_cast<unsigned long long>(rejected_),
          unacked.c_str(), resent.c_str(), again.c_str(), unretained.c_str());
  return train ? NAN : eval_mean_;
}

void SimNode::AwaitLearnerState(std::initializer_list<const char*> states, double seconds,
                                bool until_stop) {
  const double until = MonotonicSeconds() + seconds;
  while (MonotonicSeconds() < until && !(until_stop && StopRequested())) {
    ReadLearnerStatus();
    if (learner_status_.AliveWriters() == 0) return;
    for (const char* s : states) {
      if (learner_state_ == s) return;
    }
    std::this_thread::sleep_for(kSlice);
  }
}

}  // namespace rdh::nodes
