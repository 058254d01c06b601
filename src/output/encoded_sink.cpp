// WebM (VP9) and MOV (ProRes) sinks (video_sink.h): frames queue as RGBA for an encoder thread,
// which converts each (libswscale, BT.709, alpha kept where asked), encodes and muxes it; the
// file is written under a temporary name and renamed by finish(), as the MP4 sink does.
#include <atomic>
#include <mutex>
#include <thread>

extern "C" {
#include <libavutil/frame.h>
#include <libswscale/swscale.h>
}

#include "image/atomic_file.h"
#include "output/av_muxer.h"
#include "output/bounded_queue.h"
#include "output/video_sink.h"

namespace ambient::output {
namespace {

// how hard VP9 works for an x264 preset name: libvpx's deadline and cpu-used
void vp9Speed(const std::string& preset, AVDictionary** d) {
  const char* names[] = {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower", "veryslow"};
  int i = 2;
  for (int k = 0; k < 9; ++k)
    if (preset == names[k]) i = k;
  av_dict_set(d, "deadline", i <= 2 ? "realtime" : "good", 0);
  const int cpu_used[] = {8, 7, 6, 5, 4, 3, 2, 1, 0};
  av_dict_set_int(d, "cpu-used", cpu_used[i], 0);
  av_dict_set(d, "row-mt", "1", 0);
}

// the codec of a format, opened with its settings
detail::CodecContextPtr openCodec(VideoFormat format, const VideoOptions& o) {
  if (o.width <= 0 || o.height <= 0 || o.width % 2 != 0 || o.height % 2 != 0)
    throw EncodeError("video size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                      " must be positive and even");
  if (o.fps <= 0) throw EncodeError("fps must be positive, got " + std::to_string(o.fps));
  AVDictionary* d = nullptr;
  detail::CodecContextPtr ctx;
  if (format == VideoFormat::WebM) {
    // constant quality: x264's crf 0..51 onto VP9's 0..63, with no bitrate cap
    av_dict_set_int(&d, "crf", (o.crf * 63 + 25) / 51, 0);
    av_dict_set(&d, "b", "0", 0);
    vp9Speed(o.preset, &d);
    ctx = detail::openEncoder("libvpx-vp9", "VP9", o.width, o.height, o.fps,
                              o.alpha ? AV_PIX_FMT_YUVA420P : AV_PIX_FMT_YUV420P, &d, false);
  } else {
    // ProRes 4444 with a 16-bit alpha, or 422 HQ when the frames are opaque
    av_dict_set(&d, "profile", o.alpha ? "4444" : "hq", 0);
    ctx = detail::openEncoder("prores_ks", "ProRes", o.width, o.height, o.fps,
                              o.alpha ? AV_PIX_FMT_YUVA444P10LE : AV_PIX_FMT_YUV422P10LE, &d, true);
  }
  av_dict_free(&d);
  return ctx;
}

class EncodedSink : public FrameSink {
 public:
  EncodedSink(const std::string& path, VideoFormat format, const VideoOptions& o)
      : path_(path), options_(o), temp_(path, format == VideoFormat::WebM ? ".webm" : ".mov"), queue_(3) {
    detail::CodecContextPtr codec = openCodec(format, o);
    const AVPixelFormat target = codec->pix_fmt;
    mux_ = std::make_unique<detail::EncoderMuxer>(std::move(codec), format == VideoFormat::WebM ? "webm" : "mov",
                                                  temp_.path(), path);
    scale_ = sws_getContext(o.width, o.height, AV_PIX_FMT_RGBA, o.width, o.height, target,
                            SWS_BILINEAR | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
    if (scale_ == nullptr) throw EncodeError("cannot convert RGBA frames for '" + path + "'");
    // RGB -> Y'CbCr with BT.709's matrix, limited range
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(scale_, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
    thread_ = std::thread([this] { run(); });
  }
  ~EncodedSink() override {
    stop();
    sws_freeContext(scale_);
  }

  void write(const image::Image& frame, int index) override { submit(image::Image(frame), index); }

  void submit(image::Image&& frame, int index) override {
    detail::checkNextFrame(path_, closed_, frame, index, last_index_, options_.width, options_.height);
    // a failed encoder thread cancels the queue, so push returns false instead of blocking
    if (!queue_.push(std::move(frame))) fail(error().empty() ? "'" + path_ + "' was aborted" : error());
    last_index_ = index;
    ++frames_;
  }

  void finish() override {
    if (closed_) return;
    if (frames_ == 0) fail("no frames were rendered; '" + path_ + "' was not written");
    queue_.close();
    if (thread_.joinable()) thread_.join();
    if (!error().empty()) fail(error());
    try {
      temp_.commit();
    } catch (const std::exception& e) {
      fail(e.what());
    }
    closed_ = true;
  }

  void abort() override { stop(); }

 private:
  // the encoder thread: each queued frame converted, encoded and muxed; then flush and trailer
  void run() {
    try {
      detail::FramePtr yuv(av_frame_alloc());
      if (!yuv) throw EncodeError("out of memory allocating a frame");
      const AVCodecContext* c = mux_->codec();
      yuv->format = c->pix_fmt, yuv->width = c->width, yuv->height = c->height;
      if (av_frame_get_buffer(yuv.get(), 0) < 0) throw EncodeError("out of memory allocating a frame");
      long pts = 0;
      while (std::optional<image::Image> frame = queue_.pop()) {
        if (cancelled_) return;
        if (av_frame_make_writable(yuv.get()) < 0) throw EncodeError("cannot reuse the video frame");
        const uint8_t* src[4] = {frame->rgba.data(), nullptr, nullptr, nullptr};  // swscale reads 4 planes
        const int stride[4] = {frame->width * 4, 0, 0, 0};
        sws_scale(scale_, src, stride, 0, frame->height, yuv->data, yuv->linesize);
        yuv->pts = pts++;
        mux_->send(yuv.get());
      }
      if (!cancelled_) mux_->finish();
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      error_ = e.what();
      queue_.cancel();  // unblocks a producer waiting in submit()
    }
  }

  std::string error() {
    std::lock_guard lock(mutex_);
    return error_;
  }

  [[noreturn]] void fail(const std::string& why) {
    stop();
    throw EncodeError(why);
  }

  // stop the thread and drop the file (idempotent; a committed file stays)
  void stop() {
    cancelled_ = true;
    queue_.cancel();
    if (thread_.joinable()) thread_.join();
    mux_.reset();
    if (!temp_.committed()) temp_.discard();
    closed_ = true;
  }

  std::string path_;
  VideoOptions options_;
  image::TempFile temp_;
  std::unique_ptr<detail::EncoderMuxer> mux_;
  SwsContext* scale_ = nullptr;
  BoundedQueue<image::Image> queue_;
  std::thread thread_;
  std::atomic<bool> cancelled_{false};
  std::mutex mutex_;
  std::string error_;  // the encoder thread's first error
  long frames_ = 0;
  int last_index_ = -1;
  bool closed_ = false;
};

}  // namespace

std::unique_ptr<FrameSink> makeEncodedSink(const std::string& path, VideoFormat format, const VideoOptions& options) {
  return std::make_unique<EncodedSink>(path, format, options);
}

}  // namespace ambient::output
