#pragma once
// Progress output of a training run: on a terminal a status line redrawn in place (steps, rate,
// ETA, last test return); in a log file one line per evaluation.
#include <cstdint>
#include <string>

#include "nodes/run/run_folder.h"

namespace rdh::nodes {

class Progress {
 public:
  Progress(int64_t start_steps, int64_t t_max);
  void Row(const LogRow& row);   // an evaluation: always one line
  void Tick(int64_t env_steps);  // status line, on a terminal only (rate-limited)
  void Done();

 private:
  std::string Status(int64_t env_steps) const;
  bool tty_;
  int64_t start_steps_, t_max_;
  double start_, last_draw_ = 0;
  double last_test_;
};

}  // namespace rdh::nodes
