// libx264 alone on pre-converted frames: see x264_bench.h.
#include "bench/x264_bench.h"

#include <sys/resource.h>

#include <chrono>
#include <vector>

#include "output/h264_encoder.h"
#include "output/yuv_convert.h"

namespace ambient::output {
double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto seconds = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

struct X264Bench::Impl {
  Mp4Options options;
  std::vector<detail::FramePtr> frames;
};

X264Bench::X264Bench(const Mp4Options& options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
}

X264Bench::~X264Bench() = default;

void X264Bench::add(const image::Image& frame) {
  const Mp4Options& o = impl_->options;
  if (frame.width != o.width || frame.height != o.height)
    throw EncodeError("x264 benchmark: frame size differs from the encoder's");
  detail::FramePtr f = detail::allocYuvFrame(o.width, o.height);
  rgbaToYuv420Bt709(frame.rgba.data(), o.width, o.height, f->data[0], f->linesize[0],
                    f->data[1], f->linesize[1], f->data[2], f->linesize[2]);
  impl_->frames.push_back(std::move(f));
}

X264BenchResult X264Bench::run() {
  std::vector<detail::FramePtr>& frames = impl_->frames;
  if (frames.empty()) throw EncodeError("x264 benchmark needs at least one frame");
  detail::CodecContextPtr codec = detail::openH264Encoder(impl_->options, true);
  detail::PacketPtr packet(av_packet_alloc());
  if (!packet) throw EncodeError("out of memory allocating a packet");

  // every packet the encoder has ready, counted and dropped
  long packets = 0;
  auto drain = [&] {
    for (;;) {
      const int ret = avcodec_receive_packet(codec.get(), packet.get());
      if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
      if (ret < 0) throw EncodeError("H.264 encoding failed: " + detail::avError(ret));
      ++packets;
      av_packet_unref(packet.get());
    }
  };

  // the timed part: send every frame, then flush
  const double cpu0 = processCpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (size_t n = 0; n < frames.size(); ++n) {
    frames[n]->pts = static_cast<int64_t>(n);
    const int ret = avcodec_send_frame(codec.get(), frames[n].get());
    if (ret < 0) throw EncodeError("H.264 encoding failed: " + detail::avError(ret));
    drain();
  }
  avcodec_send_frame(codec.get(), nullptr);
  drain();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = processCpuSeconds() - cpu0;

  const long n = static_cast<long>(frames.size());
  if (packets != n)
    throw EncodeError("x264 benchmark: " + std::to_string(packets) + " packets for " +
                      std::to_string(n) + " frames");
  return {n, wall > 0 ? n / wall : 0.0, wall > 0 ? 100.0 * cpu / wall : 0.0};
}

}  // namespace ambient::output
