// libx264 alone: encoding speed on pre-made yuv420p frames with the MP4 sink's settings, so
// `ambient bench` can tell the encoder's ceiling apart from drawing and conversion.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "output/h264_encoder.h"
#include "output/mp4_sink.h"

namespace ambient::output {
namespace {

// luma of a disc into the Y plane and a colour into U/V (BT.709 limited-range values)
void drawDisc(AVFrame* f, double cx, double cy, double r, uint8_t y, uint8_t u, uint8_t v) {
  const int x0 = std::max(0, int(cx - r)), x1 = std::min(f->width - 1, int(cx + r));
  const int y0 = std::max(0, int(cy - r)), y1 = std::min(f->height - 1, int(cy + r));
  for (int py = y0; py <= y1; ++py) {
    for (int px = x0; px <= x1; ++px) {
      if ((px - cx) * (px - cx) + (py - cy) * (py - cy) > r * r) continue;
      f->data[0][py * f->linesize[0] + px] = y;
      f->data[1][(py / 2) * f->linesize[1] + px / 2] = u;
      f->data[2][(py / 2) * f->linesize[2] + px / 2] = v;
    }
  }
}

// white with a static grid, 12 discs on closed orbits and a moving trail of small dots: the
// kind of picture a simulation gives (mostly static, a few per cent of pixels change)
void drawContent(AVFrame* f, int k, int period) {
  const int w = f->width, h = f->height;
  for (int y = 0; y < h; ++y) std::memset(f->data[0] + y * f->linesize[0], 235, w);
  for (int y = 0; y < h / 2; ++y) {
    std::memset(f->data[1] + y * f->linesize[1], 128, w / 2);
    std::memset(f->data[2] + y * f->linesize[2], 128, w / 2);
  }
  for (int y = 0; y < h; y += std::max(8, h / 12))
    std::memset(f->data[0] + y * f->linesize[0], 200, w);
  const double phase = 2.0 * std::numbers::pi * k / period;
  const double scale = h / 1080.0;
  for (int i = 0; i < 12; ++i) {
    const double a = phase + i * 0.52;
    const double cx = w * (0.5 + 0.38 * std::cos(a + i)),
                 cy = h * (0.5 + 0.38 * std::sin(2 * a + i));
    drawDisc(f, cx, cy, (18 + 3 * i) * scale, uint8_t(60 + 10 * i), uint8_t(90 + 8 * i), 170);
    for (int t = 1; t < 40; ++t) {
      const double b = a - 0.01 * t;
      drawDisc(f, w * (0.5 + 0.38 * std::cos(b + i)), h * (0.5 + 0.38 * std::sin(2 * b + i)),
               3 * scale + 1, 120, 128, 128);
    }
  }
}

}  // namespace

double benchmarkX264(int width, int height, int frames, int fps, int crf,
                     const std::string& preset) {
  if (frames <= 0) throw EncodeError("x264 benchmark needs at least one frame");
  Mp4Options options;
  options.width = width;
  options.height = height;
  options.fps = fps;
  options.crf = crf;
  options.preset = preset;
  detail::CodecContextPtr codec = detail::openH264Encoder(options, true);

  // pre-made frames, played forwards and backwards so consecutive frames always differ by
  // a small step (the orbits take 10 s of video, a pace like the simulations')
  const int pool = std::clamp(frames, 2, 24);
  std::vector<detail::FramePtr> yuv;
  for (int i = 0; i < pool; ++i) {
    yuv.push_back(detail::allocYuvFrame(width, height));
    drawContent(yuv.back().get(), i, 10 * fps);
  }
  detail::PacketPtr packet(av_packet_alloc());
  if (!packet) throw EncodeError("out of memory allocating a packet");

  // encode and count packets until the encoder is drained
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
  double total_s = 0.0;
  for (int n = 0; n < frames; ++n) {
    const int pos = n % (2 * pool - 2);
    AVFrame* f = yuv[static_cast<size_t>(pos < pool ? pos : 2 * pool - 2 - pos)].get();
    f->pts = n;
    const auto t0 = std::chrono::steady_clock::now();
    const int ret = avcodec_send_frame(codec.get(), f);
    if (ret < 0) throw EncodeError("H.264 encoding failed: " + detail::avError(ret));
    drain();
    total_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const auto t0 = std::chrono::steady_clock::now();
  avcodec_send_frame(codec.get(), nullptr);
  drain();
  total_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (packets != frames) {
    throw EncodeError("x264 benchmark: " + std::to_string(packets) + " packets for " +
                      std::to_string(frames) + " frames");
  }
  return total_s > 0.0 ? frames / total_s : 0.0;
}

}  // namespace ambient::output
