#pragma once
// A one-line progress bar on stderr (frames, fps, ETA), only when stderr is a terminal and
// not --quiet: scripts and CI logs get nothing but errors.
#include <chrono>
#include <string>

namespace ambient::app {

class Progress {
 public:
  Progress(std::string what, long total, bool quiet);
  ~Progress();
  void update(long done);
  void finish();  // clears the line

 private:
  std::string what_;
  long total_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

// a note for the user on stderr unless quiet (e.g. "rounded 1281x721 to 1282x722")
void note(bool quiet, const std::string& message);

}  // namespace ambient::app
