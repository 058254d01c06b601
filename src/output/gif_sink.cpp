// The GIF sink (video_sink.h): one palette for the whole clip needs every frame's colours
// before the first frame is encoded, so frames wait as RGB in a temporary file (memory stays at
// one frame) while a histogram counts them; finish() cuts the palette (gif_palette.h), maps
// each frame onto it and lets libavcodec's GIF encoder store only what changed between frames
// (its palette's one transparent entry marks unchanged pixels). The GIF loops forever.
#include <cstdio>
#include <cstring>
#include <vector>

extern "C" {
#include <libavutil/frame.h>
}

#include "image/atomic_file.h"
#include "output/av_muxer.h"
#include "output/gif_palette.h"
#include "output/video_sink.h"

namespace ambient::output {
namespace {

constexpr int kColors = 255;  // and entry 255, transparent, for unchanged pixels

class GifSink : public FrameSink {
 public:
  GifSink(const std::string& path, const VideoOptions& o)
      : path_(path), options_(o), frames_file_(path, ".rgb"), out_(path, ".gif") {
    if (o.width <= 0 || o.height <= 0 || o.width > 65535 || o.height > 65535)
      throw EncodeError("GIF size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                        " must be positive and at most 65535");
    if (o.fps <= 0) throw EncodeError("fps must be positive, got " + std::to_string(o.fps));
    frames_ = std::fopen(frames_file_.path().c_str(), "w+b");
    if (frames_ == nullptr) throw EncodeError("cannot write '" + path + "' (its frames' temporary file)");
    rgb_.resize(static_cast<size_t>(o.width) * o.height * 3);
  }
  ~GifSink() override { close(); }

  void write(const image::Image& frame, int index) override {
    detail::checkNextFrame(path_, closed_, frame, index, last_index_, options_.width, options_.height);
    // RGB of the frame, counted, then kept in the file
    const size_t pixels = rgb_.size() / 3;
    for (size_t i = 0; i < pixels; ++i)
      for (int c = 0; c < 3; ++c) rgb_[i * 3 + c] = frame.rgba[i * 4 + c];
    histogram_.addRgb(rgb_.data(), pixels);
    if (std::fwrite(rgb_.data(), 1, rgb_.size(), frames_) != rgb_.size()) fail("cannot write '" + path_ + "' (disk full?)");
    last_index_ = index;
    ++frames_written_;
  }

  void finish() override {
    if (closed_) return;
    if (frames_written_ == 0) fail("no frames were rendered; '" + path_ + "' was not written");
    try {
      encode();
      out_.commit();
    } catch (const std::exception& e) {
      fail(e.what());
    }
    close();
  }

  void abort() override { close(); }

 private:
  // the palette, then every frame read back, mapped and encoded
  void encode() {
    std::vector<uint32_t> colors = histogram_.palette(kColors);
    PaletteMap map(colors);
    uint32_t palette[256] = {};  // ARGB in native order, as AV_PIX_FMT_PAL8 wants
    for (size_t i = 0; i < colors.size(); ++i) palette[i] = 0xFF000000u | colors[i];
    palette[255] = 0x00000000u;  // transparent: the encoder's "unchanged since the last frame"

    detail::EncoderMuxer mux(detail::openEncoder("gif", "GIF", options_.width, options_.height, options_.fps,
                                                 AV_PIX_FMT_PAL8, nullptr, false),
                             "gif", out_.path(), path_, loopForever().get());
    detail::FramePtr frame(av_frame_alloc());
    if (!frame) throw EncodeError("out of memory allocating a frame");
    frame->format = AV_PIX_FMT_PAL8;
    frame->width = options_.width;
    frame->height = options_.height;
    if (av_frame_get_buffer(frame.get(), 0) < 0) throw EncodeError("out of memory allocating a frame");

    std::rewind(frames_);
    std::vector<uint8_t> indices(static_cast<size_t>(options_.width));
    for (long n = 0; n < frames_written_; ++n) {
      if (std::fread(rgb_.data(), 1, rgb_.size(), frames_) != rgb_.size())
        throw EncodeError("cannot read back the frames of '" + path_ + "'");
      if (av_frame_make_writable(frame.get()) < 0) throw EncodeError("cannot reuse the GIF frame");
      for (int y = 0; y < options_.height; ++y)
        map.map(rgb_.data() + static_cast<size_t>(y) * options_.width * 3, options_.width,
                frame->data[0] + static_cast<size_t>(y) * frame->linesize[0]);
      std::memcpy(frame->data[1], palette, sizeof palette);
      frame->pts = n;
      mux.send(frame.get());
    }
    mux.finish();
  }

  // the muxer's option: loop = 0 writes the NETSCAPE2.0 block that loops forever
  struct DictDeleter {
    void operator()(AVDictionary** d) const {
      av_dict_free(d);
      delete d;
    }
  };
  static std::unique_ptr<AVDictionary*, DictDeleter> loopForever() {
    std::unique_ptr<AVDictionary*, DictDeleter> d(new AVDictionary*(nullptr));
    av_dict_set(d.get(), "loop", "0", 0);
    return d;
  }

  [[noreturn]] void fail(const std::string& why) {
    close();
    throw EncodeError(why);
  }

  // the frames' file goes in every case; the GIF stays only if committed
  void close() {
    if (frames_ != nullptr) std::fclose(frames_), frames_ = nullptr;
    frames_file_.discard();
    if (!out_.committed()) out_.discard();
    closed_ = true;
  }

  std::string path_;
  VideoOptions options_;
  image::TempFile frames_file_, out_;
  std::FILE* frames_ = nullptr;
  std::vector<uint8_t> rgb_;  // one frame, width x height x 3
  ColorHistogram histogram_;
  long frames_written_ = 0;
  int last_index_ = -1;
  bool closed_ = false;
};

}  // namespace

std::unique_ptr<FrameSink> makeGifSink(const std::string& path, const VideoOptions& options) {
  return std::make_unique<GifSink>(path, options);
}

}  // namespace ambient::output
