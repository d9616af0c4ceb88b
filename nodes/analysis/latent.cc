#include "nodes/analysis/latent.h"

#include <torch/torch.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "nodes/base/input_error.h"
#include "nodes/run/evaluation.h"
#include "nodes/run/policy_input.h"
#include "nodes/run/seeds.h"
#include "policy/cem.h"
#include "sim/env.h"

namespace rdh::nodes {
namespace {

// World states of agent 0's observations during greedy episodes, one every 5 steps.
std::vector<std::vector<sim::EntityState>> Snapshots(const RunConfig& config,
                                                     policy::AgentPolicy& policy, int count) {
  sim::Env env(EvaluationEnvConfig(config));
  ObsBatchBuilder builder(MakePolicyLayout(env), env.num_agents());
  policy::Cem cem(config.policy.cem, seeds::Acting(config.seed));
  std::vector<sim::Vec2> actions(env.num_agents());
  std::vector<std::vector<sim::EntityState>> out;
  torch::NoGradGuard no_grad;
  while (static_cast<int>(out.size()) < count) {
    env.Reset();
    for (int t = 0; !env.done() && static_cast<int>(out.size()) < count; ++t) {
      if (t % 5 == 2) {
        const auto states = env.world().states();
        out.emplace_back(states.begin(), states.end());
      }
      for (int i = 0; i < env.num_agents(); ++i) builder.Set(i, env, i);
      const torch::Tensor a = policy.Greedy(builder.Batch(env.num_agents()), cem).contiguous();
      for (int i = 0; i < env.num_agents(); ++i) {
        actions[i] = sim::Vec2(a.data_ptr<float>()[2 * i], a.data_ptr<float>()[2 * i + 1]);
      }
      env.Step(actions);
    }
  }
  return out;
}

sim::Vec2 Turn(const sim::Vec2& v, double c, double s) {
  return sim::Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

}  // namespace

LatentResult LatentCompactness(const RunConfig& config, policy::AgentPolicy& policy,
                               const LatentOptions& o) {
  policy::UtilityNet* utility = policy.utility();
  if (!utility) {
    throw ConfigError(
        "latent compactness needs a utility network (rdhnet, hpn or mlp); a "
        "deterministic actor has no action-independent representation");
  }
  if (o.observations < 2 || o.angles < 2) {
    throw std::invalid_argument("LatentOptions.observations and angles must be >= 2");
  }
  const auto snapshots = Snapshots(config, policy, o.observations);
  sim::EnvConfig turned_config = EvaluationEnvConfig(config);
  sim::Env turned(turned_config);
  ObsBatchBuilder builder(MakePolicyLayout(turned), 1);
  std::vector<Eigen::VectorXd> points;
  torch::NoGradGuard no_grad;
  for (const auto& states : snapshots) {
    for (int k = 0; k < o.angles; ++k) {
      const double angle = 2 * std::numbers::pi * k / o.angles;
      const double c = std::cos(angle), s = std::sin(angle);
      for (size_t i = 0; i < states.size(); ++i) {
        turned.mutable_world().state(static_cast<int>(i)).pos = Turn(states[i].pos, c, s);
        turned.mutable_world().state(static_cast<int>(i)).vel = Turn(states[i].vel, c, s);
      }
      builder.Set(0, turned, 0);
      if (auto* g = utility->random_generator())
        g->set_current_seed(seeds::References(config.seed));
      const torch::Tensor h =
          utility->Encode(builder.Batch(1)).hidden.reshape({-1}).to(torch::kFloat64).contiguous();
      points.push_back(Eigen::Map<const Eigen::VectorXd>(h.data_ptr<double>(), h.numel()));
    }
  }
  LatentResult r;
  r.observations = o.observations;
  r.angles = o.angles;
  r.dims = static_cast<int>(points.front().size());
  Eigen::MatrixXd x(points.size(), r.dims);
  for (size_t p = 0; p < points.size(); ++p) x.row(static_cast<Eigen::Index>(p)) = points[p];
  const Eigen::RowVectorXd centre = x.colwise().mean();
  // Within: over one observation's turns. Between: over the observations at one angle (not over
  // their means across turns, which a linear representation would average to the same point).
  for (int n = 0; n < o.observations; ++n) {
    const auto block = x.middleRows(static_cast<Eigen::Index>(n) * o.angles, o.angles);
    const Eigen::RowVectorXd mean = block.colwise().mean();
    r.within += (block.rowwise() - mean).rowwise().squaredNorm().mean();
  }
  for (int k = 0; k < o.angles; ++k) {
    Eigen::MatrixXd same_angle(o.observations, r.dims);
    for (int n = 0; n < o.observations; ++n)
      same_angle.row(n) = x.row(static_cast<Eigen::Index>(n) * o.angles + k);
    const Eigen::RowVectorXd mean = same_angle.colwise().mean();
    r.between += (same_angle.rowwise() - mean).rowwise().squaredNorm().mean();
  }
  r.within /= o.observations;
  r.between /= o.angles;
  r.ratio = r.between > 0 ? std::sqrt(r.within / r.between) : NAN;
  // PCA: the two leading eigenvectors of the covariance of every point.
  const Eigen::MatrixXd centred = x.rowwise() - centre;
  const Eigen::MatrixXd cov = centred.transpose() * centred / static_cast<double>(x.rows() - 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
  const Eigen::MatrixXd top = eig.eigenvectors().rightCols(std::min<Eigen::Index>(2, r.dims));
  const Eigen::MatrixXd proj = centred * top;
  for (Eigen::Index p = 0; p < proj.rows(); ++p) {
    const double pc1 = proj(p, proj.cols() - 1), pc2 = proj.cols() > 1 ? proj(p, 0) : 0.0;
    r.pca.push_back(
        {static_cast<double>(p / o.angles), static_cast<double>(p % o.angles), pc1, pc2});
  }
  return r;
}

std::string LatentTable(const LatentResult& r) {
  char line[256];
  std::snprintf(
      line, sizeof line,
      "observations\tangles\tdims\twithin\tbetween\tratio\n%d\t%d\t%d\t%.6g\t%.6g\t%.6g\n",
      r.observations, r.angles, r.dims, r.within, r.between, r.ratio);
  return line;
}

std::string LatentPoints(const LatentResult& r) {
  std::ostringstream s;
  s << "# observation angle pc1 pc2\n";
  char line[128];
  for (const auto& p : r.pca) {
    std::snprintf(line, sizeof line, "%d %d %.6g %.6g\n", static_cast<int>(p[0]),
                  static_cast<int>(p[1]), p[2], p[3]);
    s << line;
  }
  return s.str();
}

}  // namespace rdh::nodes
