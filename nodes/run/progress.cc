#include "nodes/run/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "nodes/base/process.h"

namespace rdh::nodes {
namespace {

std::string Duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[32];
  const long t = static_cast<long>(s);
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  }
  return buf;
}

}  // namespace

Progress::Progress(int64_t start_steps, int64_t t_max)
    : tty_(isatty(STDOUT_FILENO)),
      start_steps_(start_steps),
      t_max_(t_max),
      start_(MonotonicSeconds()),
      last_test_(NAN) {}

std::string Progress::Status(int64_t env_steps) const {
  const double elapsed = MonotonicSeconds() - start_;
  const double rate = elapsed > 0 ? (env_steps - start_steps_) / elapsed : 0;
  const double eta = rate > 0 ? (t_max_ - env_steps) / rate : NAN;
  char buf[256];
  std::snprintf(
      buf, sizeof buf, "steps %lld/%lld (%.1f%%) | %.1f steps/s | elapsed %s | ETA %s | test %.2f",
      static_cast<long long>(env_steps), static_cast<long long>(t_max_), 100.0 * env_steps / t_max_,
      rate, Duration(elapsed).c_str(), Duration(eta).c_str(), last_test_);
  return buf;
}

void Progress::Row(const LogRow& r) {
  last_test_ = r.test_return_mean;
  if (tty_) std::printf("\r\033[K");
  std::printf("eval  %s | train return %.2f | loss %.4g | updates/s %.2f\n",
              Status(r.env_steps).c_str(), r.train_return, r.loss, r.updates_per_s);
  std::fflush(stdout);
}

void Progress::Tick(int64_t env_steps) {
  if (!tty_) return;
  const double now = MonotonicSeconds();
  if (now - last_draw_ < 0.5) return;
  last_draw_ = now;
  std::printf("\r\033[K%s", Status(env_steps).c_str());
  std::fflush(stdout);
}

void Progress::Done() {
  if (tty_) std::printf("\r\033[K");
  std::fflush(stdout);
}

}  // namespace rdh::nodes
