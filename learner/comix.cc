#include "learner/comix.h"

#include <ATen/Parallel.h>
#include <omp.h>
#include <torch/torch.h>

#include <exception>
#include <stdexcept>
#include <thread>

#include "policy/check.h"

namespace rdh::learner {
void ComixConfig::Validate() const {
  policy::Require(lr > 0, "ComixConfig.lr must be > 0", lr);
  policy::Require(adam_eps > 0, "ComixConfig.adam_eps must be > 0", adam_eps);
  policy::Require(gamma >= 0 && gamma <= 1, "ComixConfig.gamma must be in [0, 1]", gamma);
  policy::Require(grad_clip > 0, "ComixConfig.grad_clip must be > 0", grad_clip);
  policy::Require(tau > 0 && tau <= 1, "ComixConfig.tau must be in (0, 1]", tau);
  policy::Require(target_update_interval >= 1, "ComixConfig.target_update_interval must be >= 1",
                  target_update_interval);
  cem.Validate();
}

Comix::Comix(const ComixConfig& config, const UtilityFactory& make_utility, int num_agents,
             int state_dim, uint64_t seed)
    : config_(config),
      num_agents_(num_agents),
      utility_(make_utility()),
      cem_(config.cem, seed),
      policy_(utility_, config.nearest_frame) {
  config_.Validate();
  target_utility_ = make_utility();
  mixer_ = MakeMixer(config_.mixer, num_agents, state_dim, config_.mixer_embed);
  target_mixer_ = MakeMixer(config_.mixer, num_agents, state_dim, config_.mixer_embed);
  CopyWeights(*utility_, *target_utility_);
  CopyWeights(*mixer_, *target_mixer_);
  for (auto& p : utility_->parameters()) params_.push_back(p);
  for (auto& p : mixer_->parameters()) params_.push_back(p);
  optimizer_ = std::make_unique<torch::optim::Adam>(
      params_, torch::optim::AdamOptions(config_.lr).eps(config_.adam_eps));
  if (auto* g = target_utility_->random_generator()) g->set_current_seed(seed ^ 0x7a67);
  if (auto* g = utility_->random_generator()) g->set_current_seed(seed ^ 0x0471);
}

torch::Tensor Comix::Frame(const policy::ObsBatch& obs) const {
  return config_.nearest_frame ? policy::NearestEntityFrame(obs) : torch::Tensor();
}

std::unique_ptr<Comix::FusedTargets> Comix::BeginFusedTargets(const policy::ObsBatch& next) {
  if (!config_.fused_targets || next.flat.scalar_type() != torch::kFloat32 ||
      (next.entity_pos.defined() && next.entity_pos.scalar_type() != torch::kFloat32)) {
    return nullptr;
  }
  if (policy::FusedRdhNet::Supports(*target_utility_, config_.cem)) {
    if (!fused_rdhnet_) {
      fused_rdhnet_ =
          std::make_unique<policy::FusedRdhNet>(static_cast<policy::RdhNetImpl&>(*target_utility_));
    }
    return BeginFusedTargets(*fused_rdhnet_, next);
  }
  if (policy::FusedMlp::Supports(*target_utility_, config_.cem)) {
    if (!fused_mlp_) {
      fused_mlp_ = std::make_unique<policy::FusedMlp>(
          static_cast<policy::MlpUtilityImpl&>(*target_utility_));
    }
    return BeginFusedTargets(*fused_mlp_, next);
  }
  return nullptr;
}

template <class Packed>
std::unique_ptr<Comix::FusedTargets> Comix::BeginFusedTargets(Packed& fast,
                                                              const policy::ObsBatch& next) {
  torch::NoGradGuard no_grad;
  if (!fast.Current()) fast.Pack();  // after every soft update
  auto targets = std::make_unique<FusedTargets>();
  const int64_t rows = next.size();
  for (int64_t r0 = 0; r0 < rows; r0 += kTargetBlockRows) {
    const policy::ObsBatch block = next.Rows(r0, std::min(kTargetBlockRows, rows - r0));
    std::shared_ptr call = fast.Begin(block, cem_, Frame(block));
    targets->blocks.push_back(
        [&fast, call](float* q) { fast.Finish(*call, 0, call->rows(), nullptr, q); });
    targets->starts.push_back(r0);
  }
  targets->q = torch::empty({rows}, torch::kFloat32);
  return targets;
}

void Comix::FusedTargets::Run() {
  float* out = q.data_ptr<float>();
  for (size_t c = next_block++; c < blocks.size(); c = next_block++) blocks[c](out + starts[c]);
}

torch::Tensor Comix::TargetsFromQ(const EpisodeBatch& batch, const torch::Tensor& q_next) {
  torch::NoGradGuard no_grad;
  const int64_t b = batch.size(), t = batch.reward.size(1), n = num_agents_;
  const torch::Tensor s_next = batch.state.narrow(1, 1, t).reshape({b * t, -1});
  const torch::Tensor qtot_next = target_mixer_->Mix(q_next.view({b * t, n}), s_next).view({b, t});
  return batch.reward + config_.gamma * (1.0 - batch.terminal) * qtot_next;
}

torch::Tensor Comix::Targets(const EpisodeBatch& batch) {
  torch::NoGradGuard no_grad;
  const int64_t t = batch.reward.size(1);
  // a*_{t+1} = CEM argmax of the target utility on the next observations, all rows at once.
  // Blocks of rows keep the [rows x samples x hidden] candidate tensors cache-sized: one huge
  // block was several times slower here (fresh multi-MB allocations page-fault on every call).
  const policy::ObsBatch next = batch.Observations(1, t);  // rows (b, t, agent)
  const int64_t rows = next.size();
  if (const std::unique_ptr<FusedTargets> targets = BeginFusedTargets(next)) {
    // Every block's draws made, the blocks on the intra-op threads (learner.threads).
    at::parallel_for(0, at::get_num_threads(), 1, [&](int64_t, int64_t) { targets->Run(); });
    return TargetsFromQ(batch, targets->q);
  }
  // The LibTorch path, block c: encode, then CEM with `draws` (null: Maximize draws its own).
  std::vector<int64_t> block_starts;
  for (int64_t r0 = 0; r0 < rows; r0 += kTargetBlockRows) block_starts.push_back(r0);
  std::vector<torch::Tensor> q_blocks(block_starts.size());
  auto run = [&](size_t c, const std::vector<torch::Tensor>* draws) {
    const policy::ObsBatch block =
        next.Rows(block_starts[c], std::min(kTargetBlockRows, rows - block_starts[c]));
    const policy::Encoding enc = target_utility_->Encode(block);
    q_blocks[c] =
        cem_.Maximize([&](const torch::Tensor& x) { return target_utility_->Evaluate(enc, x); },
                      block.size(), Frame(block), nullptr, enc.hidden.scalar_type(), draws)
            .q;
  };
  if (!block_starts.empty() && target_utility_->random_generator() == nullptr) {
    // No draws inside the network (the MLP, HPN): every block's CEM draws first, in the serial
    // order, then the blocks on the intra-op threads, each block's operations on one thread, so
    // a block's result does not depend on the thread count (with one, this is the serial loop).
    const auto params = target_utility_->parameters();
    const torch::Dtype dtype = params.empty() ? torch::kFloat32 : params[0].scalar_type();
    std::vector<std::vector<torch::Tensor>> draws;
    for (int64_t r0 : block_starts) {
      draws.push_back(cem_.Draw(std::min(kTargetBlockRows, rows - r0), dtype));
    }
    // The first block alone: it refreshes the weight caches inference keeps (HPN's
    // hypernetworks), which the other blocks then only read.
    run(0, &draws[0]);
    at::parallel_for(1, static_cast<int64_t>(block_starts.size()), 1, [&](int64_t c0, int64_t c1) {
      torch::NoGradGuard no_grad_here;  // grad mode is per thread
      for (int64_t c = c0; c < c1; ++c) run(c, &draws[c]);
    });
  } else {
    // RDHNet's references are drawn in Encode: the blocks in order.
    for (size_t c = 0; c < block_starts.size(); ++c) run(c, nullptr);
  }
  return TargetsFromQ(batch, torch::cat(q_blocks));
}

TrainStats Comix::Train(const EpisodeBatch& batch) {
  const int64_t b = batch.size(), t = batch.reward.size(1), n = num_agents_;
  // Qtot(s_t, a_t) of the actions taken, whole batch in one call per network.
  const policy::ObsBatch now = batch.Observations(0, t);
  const torch::Tensor actions = batch.actions.reshape({b * t * n, -1});
  const torch::Tensor s = batch.state.narrow(1, 0, t).reshape({b * t, -1});
  auto online_qtot = [&] {
    return mixer_->Mix(utility_->Forward(now, actions).view({b * t, n}), s).view({b, t});
  };
  torch::Tensor y, qtot;
  std::unique_ptr<FusedTargets> targets;
  if (at::get_num_threads() >= 2) targets = BeginFusedTargets(batch.Observations(1, t));
  if (targets == nullptr) {
    y = Targets(batch);  // [B, T]
    qtot = online_qtot();
  } else {
    // Two threads or more: the fused target CEM (no LibTorch) starts on a thread of its own while
    // this one runs the online forward pass on one intra-op thread; then this thread takes the
    // target blocks left. The backward pass gets every thread again. The targets are the same
    // as Targets' (each block's draws are made here first, in order); the online pass is
    // LibTorch's one-thread arithmetic. omp_set_num_threads, not at::set_num_threads: the latter
    // also resizes LibTorch's pthreadpool (caffe2::pthreadpool, QNNPACK's) on every call, and
    // its fresh workers spun on the helper's core (13% of a COMIX step's samples in perf; the
    // two-thread step took 52 ms instead of 37, bench/RESULTS.md).
    std::exception_ptr failed;
    std::thread helper([&] {
      try {
        targets->Run();
      } catch (...) {
        failed = std::current_exception();
      }
    });
    const int threads = at::get_num_threads();
    omp_set_num_threads(1);
    try {
      qtot = online_qtot();
    } catch (...) {
      omp_set_num_threads(threads);
      targets->next_block = targets->blocks.size();  // the helper stops after its block
      helper.join();
      throw;
    }
    omp_set_num_threads(threads);
    targets->Run();
    helper.join();
    if (failed) std::rethrow_exception(failed);
    y = TargetsFromQ(batch, targets->q);
  }
  const torch::Tensor mask = batch.filled;
  const torch::Tensor count = mask.sum().clamp_min(1.0);
  const torch::Tensor td = (qtot - y) * mask;
  const torch::Tensor loss = td.pow(2).sum() / count;
  optimizer_->zero_grad();
  loss.backward();
  const double grad_norm = torch::nn::utils::clip_grad_norm_(params_, config_.grad_clip);
  optimizer_->step();
  ++steps_;
  UpdateTargets();
  TrainStats stats;
  stats.loss = loss.item<double>();
  stats.mean_q = ((qtot.detach() * mask).sum() / count).item<double>();
  stats.grad_norm = grad_norm;
  return stats;
}

void Comix::UpdateTargets() {
  if (config_.target_update == TargetUpdate::kSoft) {
    SoftUpdate(*utility_, *target_utility_, config_.tau);
    SoftUpdate(*mixer_, *target_mixer_, config_.tau);
  } else if (steps_ % config_.target_update_interval == 0) {
    CopyWeights(*utility_, *target_utility_);
    CopyWeights(*mixer_, *target_mixer_);
  }
}

void Comix::Save(torch::serialize::OutputArchive& archive) const {
  WriteModule(archive, "utility.", *utility_);
  WriteModule(archive, "target_utility.", *target_utility_);
  WriteModule(archive, "mixer.", *mixer_);
  WriteModule(archive, "target_mixer.", *target_mixer_);
  torch::serialize::OutputArchive opt;
  optimizer_->save(opt);
  archive.write("optimizer", opt);
  archive.write("learner.steps", torch::tensor({steps_}));
  archive.write("learner.cem_rng", const_cast<policy::Cem&>(cem_).generator().get_state());
  if (auto* g = utility_->random_generator()) archive.write("utility.rng", g->get_state());
  if (auto* g = target_utility_->random_generator())
    archive.write("target_utility.rng", g->get_state());
}

void Comix::Load(torch::serialize::InputArchive& archive) {
  ReadModule(archive, "utility.", *utility_);
  ReadModule(archive, "target_utility.", *target_utility_);
  ReadModule(archive, "mixer.", *mixer_);
  ReadModule(archive, "target_mixer.", *target_mixer_);
  torch::serialize::InputArchive opt;
  archive.read("optimizer", opt);
  optimizer_->load(opt);
  auto read = [&archive](const std::string& key) { return ReadTensor(archive, key); };
  steps_ = read("learner.steps")[0].item<int64_t>();
  cem_.generator().set_state(read("learner.cem_rng"));
  if (auto* g = utility_->random_generator()) g->set_state(read("utility.rng"));
  if (auto* g = target_utility_->random_generator()) g->set_state(read("target_utility.rng"));
}

}  // namespace rdh::learner
