// The render pipeline (pipeline.h): simulation thread -> queue -> draw -> sink.
#include "pipeline/pipeline.h"

#include <cmath>
#include <exception>
#include <thread>

#include "image/alpha.h"
#include "output/bounded_queue.h"
#include "output/mp4_sink.h"
#include "output/png_sink.h"
#include "output/video_sink.h"
#include "render/offscreen_renderer.h"
#include "sim/stop.h"
#include "study/output_path.h"

namespace ambient::pipeline {
namespace {

struct Queued {
  int index;
  viz::Frame frame;
};

void call(const std::function<void()>& f) {
  if (f) f();
}

}  // namespace

void writeStill(const viz::Frame& frame, int msaa, const std::string& path) {
  render::OffscreenRenderer renderer({frame.width, frame.height, msaa});
  image::Image image = renderer.draw(frame);
  image::unpremultiply(image);  // a transparent background's edges, as PNG stores them
  study::makeParentDirectories(path);
  auto sink = output::makePngSink(path);
  sink->write(image, 0);
  sink->finish();
}

PipelineResult runPipeline(const scene::RenderSpec& spec, const PipelineJob& job,
                           const PipelineHooks& hooks) {
  const bool is_video = job.output == FrameOutput::Video;
  const int w = spec.width, h = spec.height;
  render::OffscreenRenderer renderer({w, h, spec.msaa, true, job.rasterizer_threads});
  auto stop = [&] { return hooks.stop && hooks.stop(); };

  std::unique_ptr<output::FrameSink> sink;
  output::Mp4Sink* video = nullptr;  // the sink when it takes frames in bands
  const output::VideoFormat format = output::videoFormatOf(job.path).value_or(output::VideoFormat::Mp4);
  if (is_video && format == output::VideoFormat::Mp4) {
    output::Mp4Options o;
    o.width = w;
    o.height = h;
    o.fps = static_cast<int>(std::lround(spec.fps));
    o.crf = spec.crf;
    o.preset = spec.preset;
    study::makeParentDirectories(job.path);
    auto mp4 = output::makeMp4Sink(job.path, o);
    if (spec.msaa == 0) video = mp4.get();  // banded read back is single-sampled only
    sink = std::move(mp4);
  } else if (is_video) {
    // GIF, WebM, MOV: whole frames, alpha kept where the job asks for it
    output::VideoOptions o{w, h, static_cast<int>(std::lround(spec.fps)), spec.crf, spec.preset, job.transparent};
    study::makeParentDirectories(job.path);
    sink = output::makeVideoSink(job.path, format, o);
  } else {
    const auto level = spec.png == scene::PngLevel::Small ? image::PngLevel::Small : image::PngLevel::Fast;
    sink = output::makePngSequenceSink(job.path, level, 2);
  }
  // the encoder started its threads in the sink's constructor: tuning this thread now leaves
  // them as they are
  if (is_video) call(hooks.tune_thread);

  // the simulation thread: frames in order into a bounded queue, stopping when asked
  output::BoundedQueue<Queued> queue(4);
  std::exception_ptr sim_error;
  std::thread producer([&] {
    try {
      if (is_video) call(hooks.tune_thread);
      for (int i = job.first; i < job.last && !stop(); ++i)
        if (!queue.push({i, job.frameAt(i)})) break;
    } catch (const sim::Stopped&) {
      // a stop request inside the simulation (sim/stop.h): the frames so far still make a
      // shorter output, as a stop between frames does
    } catch (...) {
      sim_error = std::current_exception();
    }
    queue.close();
  });

  // this thread: draw and hand each image to the sink
  PipelineResult result;
  try {
    while (auto item = queue.pop()) {
      const int index = is_video ? item->index - job.first : item->index;
      if (video) {
        // each band of rows converted to yuv420p while it is in cache
        video->beginFrame(index);
        renderer.drawInBands(item->frame, kVideoBandRows, [video](const uint8_t* rgba, int y0, int rows) {
          video->writeRows(rgba, y0, rows);
        });
        video->endFrame();
      } else {
        // draw into a buffer the sink has finished with and hand it over without a copy
        image::Image img = sink->spare();
        renderer.draw(item->frame, img);
        if (job.transparent) image::unpremultiply(img);  // premultiplied blending -> straight alpha
        sink->submit(std::move(img), index);
      }
      ++result.written;
      if (hooks.progress) hooks.progress(result.written);
    }
  } catch (...) {
    queue.cancel();
    producer.join();
    sink->abort();
    throw;
  }
  producer.join();
  result.stopped = stop();
  if (sim_error) {
    sink->abort();
    std::rethrow_exception(sim_error);
  }
  if (result.written == 0) sink->abort();
  else sink->finish();
  return result;
}

}  // namespace ambient::pipeline
