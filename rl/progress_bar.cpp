// ProgressBar drawing.
#include "rl/progress_bar.hpp"

#include <unistd.h>

#include <cstdio>

namespace mpyr::rl {

ProgressBar::ProgressBar(std::string label, long total)
    : label_(std::move(label)), total_(total), terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void ProgressBar::update(long done) {
  done_ = done;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (since < (terminal_ ? 0.5 : 10.0)) return;
  last_draw_ = now;
  draw(false);
}

void ProgressBar::finish() {
  if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() > 1.0) draw(true);
}

void ProgressBar::draw(bool final_line) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fraction = total_ > 0 ? static_cast<double>(done_) / total_ : 1.0;
  const double rate = elapsed > 0 ? done_ / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - done_) / rate : 0.0;
  const int width = 30;
  const int filled = static_cast<int>(fraction * width);
  std::string bar(filled, '#');
  bar += std::string(width - filled, '.');
  std::fprintf(stderr, "%s%s [%s] %3.0f%% %ld/%ld  %.1f/s  elapsed %.0fs  eta %.0fs%s", terminal_ ? "\r" : "",
               label_.c_str(), bar.c_str(), 100.0 * fraction, done_, total_, rate, elapsed, eta,
               (final_line || !terminal_) ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace mpyr::rl
