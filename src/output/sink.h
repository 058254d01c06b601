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
  // Completes the output: flushes, finalizes, renames the temporary file to the final name.
  // Rethrows an error from the encoder thread, after removing the partial file.
  virtual void finish() = 0;
  // Stops without producing output: removes temporary files. Safe after finish() (no-op).
  virtual void abort() = 0;
};

}  // namespace ambient::output
