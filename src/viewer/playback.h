#pragma once
// Playback: the playhead over a run's sample grid. Pure logic (no clock of its own): advance()
// is given the wall-clock time that passed, so tests can drive it with fixed steps.
#include "viewer/scene_adapter.h"

namespace ambient::viewer {

class Playback {
 public:
  explicit Playback(const Timeline& timeline, double video_seconds);

  // Moves the playhead by wall_s × speed × pace while playing, never past `available` samples
  // (it waits for the simulation there); at t_end it loops or pauses.
  void advance(double wall_s, long available);
  void setPlaying(bool on) { playing_ = on; }
  void toggle() { playing_ = !playing_; }
  // Moves by whole video frames (substeps samples each) and pauses.
  void step(int frames);
  void seek(double t);      // s, clamped to [0, t_end]
  void restart() { seek(0); }

  double time() const { return t_; }
  // the history sample shown at the playhead, given `available` samples (-1 when none)
  long sampleIndex(long available) const;
  int frameIndex() const;   // video frame at the playhead
  bool playing() const { return playing_; }
  double speed() const { return speed_; }
  void setSpeed(double s);  // 0.1 .. 10
  bool loop() const { return loop_; }
  void setLoop(bool on) { loop_ = on; }
  // simulated seconds per wall second at speed 1: the scene's video pace
  double pace() const { return pace_; }
  const Timeline& timeline() const { return timeline_; }

 private:
  Timeline timeline_;
  double pace_;
  double t_ = 0;  // s, simulated
  bool playing_ = false;
  double speed_ = 1;
  bool loop_ = true;
};

}  // namespace ambient::viewer
