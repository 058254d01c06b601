// Progress bar drawing, at most ten redraws a second.
#include "app/progress.h"

#include <unistd.h>

#include <cstdio>

namespace ambient::app {

Progress::Progress(std::string what, long total, bool quiet)
    : what_(std::move(what)), total_(total), enabled_(!quiet && isatty(STDERR_FILENO)) {
  start_ = last_draw_ = std::chrono::steady_clock::now();
}

Progress::~Progress() { finish(); }

void Progress::update(long done) {
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const double eta = rate > 0 ? (total_ - done) / rate : 0;
  // [#####.....] 120/300 frames  45.2 fps  ETA 4 s
  const int width = 30;
  const int filled = total_ > 0 ? static_cast<int>(width * done / total_) : width;
  std::string bar(filled, '#');
  bar.append(width - filled, '.');
  std::fprintf(stderr, "\r%s [%s] %ld/%ld  %.1f/s  ETA %.0f s ", what_.c_str(), bar.c_str(), done,
               total_, rate, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
}

void note(bool quiet, const std::string& message) {
  if (!quiet) std::fprintf(stderr, "ambient: %s\n", message.c_str());
}

}  // namespace ambient::app
