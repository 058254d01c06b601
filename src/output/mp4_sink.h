#pragma once
// The MP4 sink: H.264 (libx264) in an MP4 file, encoded on its own thread behind a bounded
// queue. FFmpeg stays private to this layer; this header includes only image/ and std.
#include <cstdint>
#include <memory>
#include <string>

#include "output/sink.h"

namespace ambient::output {

struct Mp4Options {
  int width = 0;                    // px, even and > 0; every frame must have this size
  int height = 0;                   // px, even and > 0
  int fps = 30;                     // frames per second; the time base is 1/fps
  int crf = 20;                     // x264 constant rate factor, 0..51 (lower = better, bigger)
  std::string preset = "veryfast";  // x264 preset: ultrafast .. placebo
  std::string profile = "high";     // H.264 profile: baseline, main, high
  int threads = 0;                  // x264 threads; 0 = automatic (all cores)
  int queue_frames = 3;             // frames waiting for the encoder before write() blocks
};

// Wall time spent in the sink's stages, for `ambient bench`.
struct Mp4Stats {
  long frames = 0;             // frames encoded
  double convert_ms = 0.0;     // total RGBA -> yuv420p, on the caller's thread (yuv_convert.h)
  double encode_ms = 0.0;      // total inside avcodec send/receive (x264 has its own threads too)
  double mux_ms = 0.0;         // total writing packets and the trailer (faststart rewrite)
  double write_wait_ms = 0.0;  // total time write() blocked on a full queue (producer stalls)
};

// Frames -> yuv420p (BT.709 matrix, limited range, tagged as such) -> H.264 -> MP4 with the
// index at the front (faststart). Frame n gets pts n at time base 1/fps. The file is written
// under a temporary name beside `path` and renamed by finish(); a run finished after N frames
// is a valid video of N frames. Errors on the encoder thread are rethrown as EncodeError from
// write() or finish(), after the partial file is removed.
class Mp4Sink : public FrameSink {
 public:
  // Opens the encoder and the temporary output file. Throws EncodeError for odd or
  // non-positive sizes, fps <= 0, an unknown preset/profile, a missing libx264, or an
  // unwritable directory.
  Mp4Sink(const std::string& path, const Mp4Options& options);
  ~Mp4Sink() override;  // aborts if neither finish() nor abort() was called

  // Converts `frame` (which must be width x height) to yuv420p on this thread and queues it
  // for the encoder thread; blocks while the queue is full.
  // Frames are encoded in call order; `index` only has to increase.
  void write(const image::Image& frame, int index) override;
  // write(), keeping the image for spare(): the next frame can be drawn into the same pixels.
  void submit(image::Image&& frame, int index) override;
  image::Image spare() override;

  // The frame in bands instead of one image (render::Renderer::drawInBands): each band is
  // converted while it is still in cache. beginFrame(index), then writeRows() for every row
  // top to bottom (rgba: `rows` rows of width x 4 bytes, rows even), then endFrame(), which
  // queues the frame (blocking while the queue is full). Throws EncodeError.
  void beginFrame(int index);
  void writeRows(const uint8_t* rgba, int y0, int rows);
  void endFrame();
  // Flushes the encoder, writes the trailer, renames to `path`. Throws EncodeError if no frame
  // was written or anything failed (the partial file is then removed). Later calls do nothing.
  void finish() override;
  // Stops the encoder thread and removes the temporary file. No-op after finish().
  void abort() override;

  // Timings so far; complete after finish().
  Mp4Stats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

std::unique_ptr<Mp4Sink> makeMp4Sink(const std::string& path, const Mp4Options& options);

}  // namespace ambient::output
