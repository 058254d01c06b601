#pragma once
// VideoExport: renders the edited scene to an MP4 file on a thread of its own (its own run,
// picture and OSMesa context), so the session stays responsive; progress and cancel.
#include <atomic>
#include <mutex>
#include <string>
#include <thread>

#include "scene/scene_spec.h"

namespace ambient::viewer {

struct VideoProgress {
  bool running = false;
  int done = 0, total = 0;  // frames
  std::string result;       // "" while running; then "wrote PATH", "cancelled" or the error
};

class VideoExport {
 public:
  VideoExport() = default;
  ~VideoExport();  // cancels a running export and waits for it
  VideoExport(const VideoExport&) = delete;
  VideoExport& operator=(const VideoExport&) = delete;

  // Starts writing `spec` ([render] size, fps and duration) to `path`; false if one is running.
  bool start(const scene::SceneSpec& spec, const std::string& path);
  void cancel() { cancel_ = true; }
  VideoProgress progress() const;
  // Waits for the export to end, at most timeout_s; true if it ended (tests).
  bool wait(double timeout_s);

 private:
  void run(scene::SceneSpec spec, std::string path);
  void finish(const std::string& result);

  std::thread thread_;
  std::atomic<bool> cancel_{false}, running_{false};
  std::atomic<int> done_{0}, total_{0};
  mutable std::mutex mutex_;
  std::string result_;
};

}  // namespace ambient::viewer
