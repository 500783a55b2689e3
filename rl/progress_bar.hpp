// A progress line on stderr for long commands: done/total, rate and ETA, redrawn at most twice a
// second (a new line each time when stderr is not a terminal, so logs stay readable).
#pragma once

#include <chrono>
#include <string>

namespace mpyr::rl {

class ProgressBar {
 public:
  ProgressBar(std::string label, long total);
  void update(long done);
  void finish();

 private:
  std::string label_;
  long total_;
  long done_ = 0;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  void draw(bool final_line);
};

}  // namespace mpyr::rl
