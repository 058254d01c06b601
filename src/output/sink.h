#pragma once
// Frame sinks: where rendered images go (Manim's SceneFileWriter). The runner hands each image
// to a sink; the renderer never opens files.
#include <memory>
#include <stdexcept>
#include <string>

#include "image/image.h"

namespace ambient::output {

// Thrown for any failure to write or encode output.
class EncodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Takes frame `index` (0-based, increasing). May queue it for another thread; blocks when
  // that queue is full so memory stays flat. Throws EncodeError (possibly from an earlier frame).
  virtual void write(const image::Image& frame, int index) = 0;
  // write(), taking the pixels instead of copying them: a queueing sink saves a frame-sized
  // copy (8 MB at 1080p). The default copies.
  virtual void submit(image::Image&& frame, int index) { write(frame, index); }
  // An image to draw the next frame into: a buffer the sink has finished with, or an empty
  // image when it has none (the renderer sizes it). With submit() it keeps a render free of
  // per-frame allocations and copies.
  virtual image::Image spare() { return {}; }
  // Completes the output: flushes, finalizes, renames the temporary file to the final name.
  // Rethrows an error from the encoder thread, after removing the partial file.
  virtual void finish() = 0;
  // Stops without producing output: removes temporary files. Safe after finish() (no-op).
  virtual void abort() = 0;
};

}  // namespace ambient::output
