#pragma once
// The simulator process: runs episodes in lockstep with one agent process per agent. Each step it
// publishes every agent's own observation, waits (up to runtime.step_timeout_ms) for each live
// agent's action, applies a zero force for an agent that missed it (counted, and marked in the
// transition), steps the world, and publishes the world state and the learner's transition. It
// runs the greedy evaluations on the learner's schedule and never runs ahead of the learner by
// more than runtime.max_episode_lag training episodes.
#include <cstdint>
#include <deque>
#include <initializer_list>
#include <memory>
#include <vector>

#include "nodes/base/process.h"
#include "nodes/dds/topics.h"
#include "nodes/run/run_config.h"
#include "nodes/runtime/status.h"
#include "sim/env.h"

namespace rdh::nodes {

struct SimNodeOptions {
  int evaluate_episodes = 0;  // > 0: no learner; run this many greedy episodes, then exit
};

class SimNode {
 public:
  SimNode(const RunConfig& config, const SimNodeOptions& options);
  // Runs until t_max training env steps (or the evaluation) are done, or a stop signal; returns
  // the mean return of the evaluation mode (NaN when training).
  double Run();

  int64_t env_steps() const { return env_steps_; }
  uint64_t missed() const { return missed_; }
  uint64_t rejected() const { return rejected_; }

 private:
  struct AgentLink {
    dds::Writer<msg::Observation> observation;
    dds::Reader<msg::Action> action;
    bool live = false;
    // Since the agent (re)joined, it answered a step or missed its long first deadline: later
    // steps wait the step timeout and its observation is not sent again.
    bool warm = false;
    bool resent = false;  // its first observation was sent again since it (re)joined (logged)
  };
  bool Live(int agent);
  bool WaitForAgents();
  bool WaitForLearner(bool at_start);
  // One episode; returns its return. Training episodes publish transitions.
  double RunEpisode(sim::Env& env, bool test);
  // Observes one agent into the transition slot's rows (and obs_scratch_); ObserveAll also takes
  // the state, for the slot after the last action.
  void ObserveAgent(sim::Env& env, int agent);
  void ObserveAll(sim::Env& env);
  // Publishes the agent's observation from what ObserveAgent just filled.
  void PublishObservation(int agent, uint32_t step, bool test);
  // Waits for every live agent's action for `step`; an agent's first observation after it joined
  // is sent again every kFirstObservationResend until it answers (see sim_node.cc).
  void CollectActions(sim::Env& env, uint32_t step, bool test);
  void PublishSlot(uint32_t step, bool last, double reward, bool terminal);

  // What went to the learner and may have to go again: a restarted learner holds what its
  // predecessor journalled (up to the episode its status acknowledged, at least), and a reliable
  // writer does not replay to a new reader. Kept: the training episodes not yet acknowledged.
  struct SentSlot {
    uint32_t episode = 0, step = 0;
    bool last = false, terminal = false;
    double reward = 0;
    std::vector<float> state, entity_pos, entity_vel, own_vel, own_pos, flat, actions;
    std::vector<uint64_t> versions;
    std::vector<uint8_t> missed;
  };
  struct SentEpisode {
    uint32_t id = 0;
    double sent_at = 0;  // [s, monotonic] its first slot
    std::vector<SentSlot> slots;
  };
  void WriteSlot(const SentSlot& s);
  // On the learner's status: forgets what it acknowledged, and sends a restarted learner what
  // it lacks.
  void TrackLearner(bool alive);
  void ReadLearnerStatus();  // takes the learner's latest status into learner_
  // Reads the learner's status every slice until it is in one of `states`, its writers are
  // gone or `seconds` have passed; with `until_stop`, also until a stop is requested.
  void AwaitLearnerState(std::initializer_list<const char*> states, double seconds,
                         bool until_stop);
  // Training env steps sent and not acknowledged: in the kept episodes newer than the learner's
  // last (see max_episode_lag), the unfinished one included.
  int64_t UnacknowledgedSteps() const;
  int64_t UnfinishedSteps() const;  // of the training episode a stop cut short (0: none)
  void PublishWorld(const sim::Env& env, bool test, double reward, double ret);
  void Evaluate();
  void UpdateStatus();

  RunConfig config_;
  SimNodeOptions options_;
  Topics topics_;
  sim::Env env_, eval_env_;
  int n_;
  bool send_absolute_;  // the network reads absolute positions (flat MPE layout, HPN)
  dds::Participant participant_;
  NamespaceGuard guard_;
  std::vector<AgentLink> agents_;
  dds::WaitSet actions_waitset_;
  dds::Writer<msg::WorldState> world_;
  dds::Writer<msg::Transition> transitions_;
  dds::Writer<msg::EpisodeSummary> episodes_;
  dds::Writer<msg::Evaluation> evaluations_;
  dds::Reader<msg::NodeStatus> learner_status_;
  StatusPublisher status_;
  msg::NodeStatus learner_{};
  std::string learner_state_;
  bool learner_seen_ = false;

  // The step in progress.
  uint32_t episode_ = 0;
  std::vector<sim::Vec2> actions_;
  std::vector<bool> got_;
  std::vector<uint64_t> versions_;
  std::vector<uint8_t> missed_now_;
  sim::Observation obs_scratch_;
  std::vector<msg::ObservedEntity> others_;
  std::vector<msg::Entity> entities_;
  // The transition slot being built (observations of every agent before the action).
  std::vector<float> state_, entity_pos_, entity_vel_, own_vel_, own_pos_, flat_, slot_actions_;

  int64_t env_steps_ = 0, train_episodes_ = 0, next_eval_ = 0;
  int64_t evaluated_at_ = -1;  // env steps of the last evaluation published
  int64_t last_train_episode_ = -1;
  uint64_t missed_ = 0, rejected_ = 0, stale_ = 0, received_ = 0;
  uint64_t resent_ = 0;  // first observations sent again (see CollectActions)
  std::deque<SentEpisode> sent_;
  double learner_started_ = 0;   // [s, monotonic] when the learner's process started
  double last_catch_up_ = -1e9;  // [s, monotonic] episodes last sent again
  uint64_t episodes_sent_again_ = 0, unretained_ = 0;
  double eval_mean_ = 0;
  // Where a step's time goes (for the closed-loop benchmark): waiting for the agents' actions
  // (DDS round trip + their inference) and everything else (physics, publishing).
  double wait_seconds_ = 0, step_seconds_ = 0;
  double next_step_ = 0;  // [s, monotonic] when runtime.step_hz lets the next step start
  int64_t timed_steps_ = 0;
};

}  // namespace rdh::nodes
