// Joining MP4 parts by stream copy (mp4_concat.h): the first part's stream parameters go into
// the output; each part's packets follow with their timestamps shifted by the frames before it,
// so the joined video plays as if it had been encoded in one go (each part starts with an IDR
// frame, so decoding never crosses a join).
#include "output/mp4_concat.h"

#include <cstring>
#include <memory>

extern "C" {
#include <libavformat/avformat.h>
}

#include "image/atomic_file.h"
#include "output/h264_encoder.h"

namespace ambient::output {
namespace {

// an opened input with its one video stream
struct Part {
  AVFormatContext* format = nullptr;
  AVStream* stream = nullptr;
  std::string path;
  explicit Part(const std::string& p) : path(p) {
    int ret = avformat_open_input(&format, p.c_str(), nullptr, nullptr);
    if (ret < 0) throw ConcatInputError("cannot read '" + p + "': " + detail::avError(ret));
    ret = avformat_find_stream_info(format, nullptr);
    if (ret < 0) throw ConcatInputError("'" + p + "' is not a readable video: " + detail::avError(ret));
    for (unsigned i = 0; i < format->nb_streams; ++i)
      if (format->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_VIDEO) {
        if (stream != nullptr) throw ConcatInputError("'" + p + "' has more than one video stream");
        stream = format->streams[i];
      }
    if (stream == nullptr) throw ConcatInputError("'" + p + "' has no video stream");
    if (stream->codecpar->codec_id != AV_CODEC_ID_H264)
      throw ConcatInputError("'" + p + "' is " + avcodec_get_name(stream->codecpar->codec_id) +
                             ", not H.264: concat joins the MP4 parts of one ambient render");
  }
  ~Part() { avformat_close_input(&format); }
  Part(const Part&) = delete;
  Part& operator=(const Part&) = delete;
};

// what must match the first part for a stream copy to make one valid stream
void checkLike(const Part& first, const Part& p) {
  const AVCodecParameters* a = first.stream->codecpar;
  const AVCodecParameters* b = p.stream->codecpar;
  auto differs = [&](const std::string& what, const std::string& x, const std::string& y) {
    throw ConcatInputError("'" + p.path + "' cannot follow '" + first.path + "': its " + what + " is " + y +
                           ", the first part's " + x + " (render every part with the same scene and options)");
  };
  auto size = [](const AVCodecParameters* c) { return std::to_string(c->width) + "x" + std::to_string(c->height); };
  if (a->width != b->width || a->height != b->height) differs("size", size(a), size(b));
  const AVRational ra = first.stream->avg_frame_rate, rb = p.stream->avg_frame_rate;
  if (av_cmp_q(ra, rb) != 0)
    differs("frame rate", std::to_string(ra.num) + "/" + std::to_string(ra.den),
            std::to_string(rb.num) + "/" + std::to_string(rb.den));
  if (a->format != b->format || a->profile != b->profile || a->level != b->level || a->extradata_size != b->extradata_size ||
      (a->extradata_size > 0 && std::memcmp(a->extradata, b->extradata, static_cast<size_t>(a->extradata_size)) != 0))
    differs("H.264 parameters (SPS/PPS)", "another", "different");
}

}  // namespace

ConcatResult concatMp4(const std::vector<std::string>& paths, const std::string& path) {
  if (paths.empty()) throw ConcatInputError("no parts to join");
  detail::quietFfmpegLog();
  std::vector<std::unique_ptr<Part>> parts;
  for (const std::string& p : paths) {
    parts.push_back(std::make_unique<Part>(p));
    if (parts.size() > 1) checkLike(*parts.front(), *parts.back());
  }

  // the output: the first part's stream parameters, one tick per frame as the parts have
  image::TempFile temp(path, ".mp4");
  AVFormatContext* out = nullptr;
  int ret = avformat_alloc_output_context2(&out, nullptr, "mp4", temp.path().c_str());
  if (ret < 0 || out == nullptr) throw EncodeError("cannot create the MP4 muxer: " + detail::avError(ret));
  struct Closer {
    AVFormatContext* f;
    ~Closer() {
      if (f->pb != nullptr) avio_closep(&f->pb);
      avformat_free_context(f);
    }
  } closer{out};
  AVStream* stream = avformat_new_stream(out, nullptr);
  const AVStream* first = parts.front()->stream;
  if (stream == nullptr || avcodec_parameters_copy(stream->codecpar, first->codecpar) < 0)
    throw EncodeError("cannot set up the joined stream");
  stream->codecpar->codec_tag = 0;
  stream->time_base = first->time_base;
  stream->avg_frame_rate = first->avg_frame_rate;
  ret = avio_open(&out->pb, temp.path().c_str(), AVIO_FLAG_WRITE);
  if (ret < 0) throw EncodeError("cannot write '" + path + "': " + detail::avError(ret));
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);
  ret = avformat_write_header(out, &options);
  av_dict_free(&options);
  if (ret < 0) throw EncodeError("cannot write the MP4 header of '" + path + "': " + detail::avError(ret));

  // each part's packets, shifted by the duration of the parts before it (in the output's time
  // base: one frame is 1 / frame rate)
  ConcatResult result;
  detail::PacketPtr packet(av_packet_alloc());
  const AVRational frame = av_inv_q(first->avg_frame_rate);
  for (const auto& part : parts) {
    const int64_t shift = av_rescale_q(result.frames, frame, stream->time_base);
    long frames = 0;
    bool first_packet = true;
    while ((ret = av_read_frame(part->format, packet.get())) >= 0) {
      if (packet->stream_index != part->stream->index) {
        av_packet_unref(packet.get());
        continue;
      }
      if (first_packet && !(packet->flags & AV_PKT_FLAG_KEY))
        throw ConcatInputError("'" + part->path + "' does not start with a key frame");
      first_packet = false;
      av_packet_rescale_ts(packet.get(), part->stream->time_base, stream->time_base);
      packet->pts += shift;
      packet->dts += shift;
      packet->stream_index = 0;
      packet->pos = -1;
      ++frames;
      ret = av_interleaved_write_frame(out, packet.get());
      if (ret < 0) throw EncodeError("cannot write '" + path + "': " + detail::avError(ret));
    }
    if (frames == 0) throw ConcatInputError("'" + part->path + "' holds no frames");
    result.part_frames.push_back(frames);
    result.frames += frames;
  }
  ret = av_write_trailer(out);
  if (ret < 0) throw EncodeError("cannot finish '" + path + "': " + detail::avError(ret));
  ret = avio_closep(&out->pb);
  if (ret < 0) throw EncodeError("cannot close '" + path + "': " + detail::avError(ret));
  temp.commit();
  return result;
}

}  // namespace ambient::output
