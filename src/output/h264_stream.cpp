// The live H.264 stream: pad to even, convert, one packet a picture.
#include "output/h264_stream.h"

#include <algorithm>
#include <cstring>

#include "output/h264_encoder.h"
#include "output/sink.h"
#include "output/yuv_convert.h"

namespace ambient::output {

struct H264Stream::Impl {
  H264StreamOptions options;
  detail::CodecContextPtr codec;
  detail::FramePtr yuv;
  detail::PacketPtr packet{av_packet_alloc()};
  image::Image padded;  // an odd-sized picture, its last column/row repeated
  int width = 0, height = 0;  // px, coded (even)
  long pts = 0;

  // (re)opens the encoder for a coded size
  void open(int w, int h) {
    Mp4Options o;
    o.width = w;
    o.height = h;
    o.fps = 60;
    o.crf = options.crf;
    o.preset = options.preset;
    o.threads = options.threads;
    codec = detail::openH264Encoder(o, false, "zerolatency");
    yuv = detail::allocYuvFrame(w, h);
    width = w, height = h;
    pts = 0;
  }

  // `p` at the coded size: itself when even, else a copy with its edges repeated
  const image::Image& even(const image::Image& p) {
    if (p.width == width && p.height == height) return p;
    padded = image::Image(width, height);
    const size_t row = size_t(p.width) * 4;
    for (int y = 0; y < height; ++y) {
      uint8_t* out = padded.pixel(0, y);
      std::memcpy(out, p.pixel(0, std::min(y, p.height - 1)), row);
      if (width > p.width) std::memcpy(out + row, out + row - 4, 4);
    }
    return padded;
  }
};

H264Stream::H264Stream(H264StreamOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  if (!impl_->packet) throw EncodeError("out of memory allocating a packet");
}

H264Stream::~H264Stream() = default;

H264Packet H264Stream::encode(const image::Image& picture, bool idr) {
  Impl& m = *impl_;
  if (picture.empty()) throw EncodeError("an empty picture");
  const int w = (picture.width + 1) & ~1, h = (picture.height + 1) & ~1;
  if (!m.codec || w != m.width || h != m.height) m.open(w, h);

  // RGBA -> yuv420p into a frame libavcodec no longer holds
  int ret = av_frame_make_writable(m.yuv.get());
  if (ret < 0) throw EncodeError("cannot reuse the video frame: " + detail::avError(ret));
  AVFrame* f = m.yuv.get();
  rgbaToYuv420Bt709(m.even(picture).rgba.data(), w, h, f->data[0], f->linesize[0], f->data[1], f->linesize[1],
                    f->data[2], f->linesize[2]);
  f->pts = m.pts++;
  f->pict_type = idr ? AV_PICTURE_TYPE_I : AV_PICTURE_TYPE_NONE;  // I: an IDR (closed GOP)

  // zerolatency: the packet of this picture comes out at once
  ret = avcodec_send_frame(m.codec.get(), f);
  if (ret < 0) throw EncodeError("H.264 encoding failed: " + detail::avError(ret));
  H264Packet out;
  out.coded_width = w;
  out.coded_height = h;
  while ((ret = avcodec_receive_packet(m.codec.get(), m.packet.get())) == 0) {
    out.bytes.append(reinterpret_cast<const char*>(m.packet->data), size_t(m.packet->size));
    out.key = out.key || (m.packet->flags & AV_PKT_FLAG_KEY) != 0;
    av_packet_unref(m.packet.get());
  }
  if (ret != AVERROR(EAGAIN)) throw EncodeError("H.264 encoding failed: " + detail::avError(ret));
  if (out.bytes.empty()) throw EncodeError("libx264 held a picture back (expected none with zerolatency)");
  return out;
}

}  // namespace ambient::output
