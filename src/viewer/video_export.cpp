// The background MP4 export.
#include "viewer/video_export.h"

#include <chrono>

#include "output/mp4_sink.h"
#include "render/offscreen_renderer.h"
#include "render/imgui_lock.h"
#include "viewer/scene_adapter.h"

namespace ambient::viewer {

VideoExport::~VideoExport() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

bool VideoExport::start(const scene::SceneSpec& spec, const std::string& path) {
  if (running_) return false;
  if (thread_.joinable()) thread_.join();
  cancel_ = false;
  done_ = 0;
  total_ = 0;
  running_ = true;
  {
    std::lock_guard lock(mutex_);
    result_.clear();
  }
  thread_ = std::thread([this, spec, path] { run(spec, path); });
  return true;
}

VideoProgress VideoExport::progress() const {
  std::lock_guard lock(mutex_);
  return {running_.load(), done_.load(), total_.load(), result_};
}

bool VideoExport::wait(double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (running_ && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return !running_;
}

void VideoExport::finish(const std::string& result) {
  std::lock_guard lock(mutex_);
  result_ = result;
  running_ = false;
}

void VideoExport::run(scene::SceneSpec spec, std::string path) {
  try {
    // H.264 in yuv420p needs even sizes
    spec.render.width += spec.render.width % 2;
    spec.render.height += spec.render.height % 2;
    const Timeline tl = Timeline::of(spec);
    total_ = tl.frames;

    // the whole run first (the "fit" camera frames all of it), on the render's sample grid
    std::vector<Sample> samples;
    const std::unique_ptr<Stepper> run = makeStepper(spec);
    Stepper& stepper = *run;
    for (long k = 0;; ++k) {
      if (cancel_) return finish("cancelled");
      const double t = std::min(tl.sampleTime(k), tl.t_end);
      if (!stepper.advanceTo(t)) return finish("simulation failed: " + stepper.failure());
      samples.push_back(stepper.sample());
      if (t >= tl.t_end) break;
    }

    // then frame by frame into the encoder
    output::Mp4Options o;
    o.width = spec.render.width;
    o.height = spec.render.height;
    o.fps = static_cast<int>(std::lround(spec.render.fps));
    o.crf = spec.render.crf;
    o.preset = spec.render.preset;
    auto sink = output::makeMp4Sink(path, o);
    // the renderer's text layer uses ImGui: created, drawn and destroyed under the lock
    std::unique_ptr<render::OffscreenRenderer> renderer;
    {
      std::lock_guard lock(render::imguiLock());
      renderer = std::make_unique<render::OffscreenRenderer>(render::RenderOptions{o.width, o.height, spec.render.msaa});
    }
    struct Release {
      std::unique_ptr<render::OffscreenRenderer>& r;
      ~Release() {
        std::lock_guard lock(render::imguiLock());
        r.reset();
      }
    } release{renderer};
    const std::unique_ptr<Picture> picture = makePicture(spec, o.width, o.height);
    image::Image image;
    const long last = static_cast<long>(samples.size()) - 1;
    for (int i = 0; i < tl.frames; ++i) {
      if (cancel_) {
        sink->abort();
        return finish("cancelled");
      }
      const long k = std::min<long>(static_cast<long>(i) * tl.substeps, last);
      const viz::Frame frame = picture->frame(samples, k);
      {
        std::lock_guard lock(render::imguiLock());
        renderer->draw(frame, image);
      }
      sink->write(image, i);
      done_ = i + 1;
    }
    sink->finish();
    finish("wrote " + path);
  } catch (const std::exception& e) {
    finish(std::string("video export failed: ") + e.what());
  }
}

}  // namespace ambient::viewer
