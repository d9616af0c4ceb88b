#include "nodes/run/run_folder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "nodes/base/input_error.h"

namespace rdh::nodes {

RunFolder::RunFolder(std::filesystem::path dir, bool resume) : dir_(std::move(dir)) {
  std::filesystem::create_directories(dir_);
  std::string holder;
  // Half a second waits out a probe of the lock (reproduce.sh --status, flock -n), never a trainer.
  lock_ = FileLock::TryAcquire(lock(), &holder, std::chrono::milliseconds(500));
  if (!lock_) {
    throw RunFolderError(dir_.string() + ": " + holder +
                         " is training this run (it holds run.lock until it ends); wait for "
                         "it, or stop it and resume");
  }
  const bool had_log = std::filesystem::exists(log());
  if (!resume && had_log) {
    throw RunFolderError("--out " + dir_.string() +
                         ": already holds a run (log.csv); use --resume to continue it or "
                         "another --out");
  }
  log_.open(log(), std::ios::app);
  if (!log_) throw std::runtime_error(log().string() + ": cannot open for writing");
  if (!had_log) log_ << CsvHeader() << "\n" << std::flush;
}

std::string RunFolder::CsvHeader() {
  return "env_steps,episodes,test_return_mean,test_return_std,train_return,loss,mean_q,grad_norm,"
         "updates_per_s,env_steps_per_s,wall_time";
}

void RunFolder::WriteConfig(const std::string& yaml) const { WriteFileAtomically(config(), yaml); }

int RunFolder::DropRowsFrom(int64_t first_stale) {
  std::ifstream in(log());
  std::string line, kept;
  int dropped = 0;
  for (bool header = true; std::getline(in, line); header = false) {
    if (!header && !line.empty() && std::strtoll(line.c_str(), nullptr, 10) >= first_stale) {
      ++dropped;
      continue;
    }
    kept += line + "\n";
  }
  if (dropped == 0) return 0;
  log_.close();
  WriteFileAtomically(log(), kept);
  log_.open(log(), std::ios::app);
  if (!log_) throw std::runtime_error(log().string() + ": cannot open for writing");
  return dropped;
}

void RunFolder::Append(const LogRow& r) {
  char line[512];
  std::snprintf(line, sizeof line, "%lld,%lld,%.4f,%.4f,%.4f,%.6g,%.6g,%.6g,%.3f,%.2f,%.1f",
                static_cast<long long>(r.env_steps), static_cast<long long>(r.episodes),
                r.test_return_mean, r.test_return_std, r.train_return, r.loss, r.mean_q,
                r.grad_norm, r.updates_per_s, r.env_steps_per_s, r.wall_time);
  log_ << line << "\n" << std::flush;
}

LogRow RowAccumulator::Take(int64_t total_env_steps, int64_t total_episodes, double test_mean,
                            double test_std, double now, double wall_time) {
  const double dt = std::max(now - start, 1e-9);
  LogRow r;
  r.env_steps = total_env_steps;
  r.episodes = total_episodes;
  r.test_return_mean = test_mean;
  r.test_return_std = test_std;
  r.train_return = episodes ? return_sum / episodes : NAN;
  r.loss = updates ? loss_sum / updates : NAN;
  r.mean_q = updates ? q_sum / updates : NAN;
  r.grad_norm = updates ? grad_sum / updates : NAN;
  r.updates_per_s = updates / dt;
  r.env_steps_per_s = env_steps / dt;
  r.wall_time = wall_time;
  *this = RowAccumulator{};
  start = now;
  return r;
}

}  // namespace rdh::nodes
