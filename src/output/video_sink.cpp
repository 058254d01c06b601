// Choosing a video sink by extension (video_sink.h).
#include "output/video_sink.h"

#include "output/mp4_sink.h"

namespace ambient::output {

std::optional<VideoFormat> videoFormatOf(const std::string& path) {
  auto ends = [&](const std::string& e) {
    return path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".mp4")) return VideoFormat::Mp4;
  if (ends(".gif")) return VideoFormat::Gif;
  if (ends(".webm")) return VideoFormat::WebM;
  if (ends(".mov")) return VideoFormat::Mov;
  return std::nullopt;
}

const char* videoFormatName(VideoFormat format) {
  switch (format) {
    case VideoFormat::Mp4: return "MP4 (H.264)";
    case VideoFormat::Gif: return "GIF";
    case VideoFormat::WebM: return "WebM (VP9)";
    case VideoFormat::Mov: return "MOV (ProRes)";
  }
  return "video";
}

bool videoFormatHasAlpha(VideoFormat format) { return format == VideoFormat::WebM || format == VideoFormat::Mov; }

std::unique_ptr<FrameSink> makeVideoSink(const std::string& path, VideoFormat format, const VideoOptions& o) {
  if (o.alpha && !videoFormatHasAlpha(format))
    throw EncodeError(std::string(videoFormatName(format)) +
                      " has no alpha channel: write a .webm, a .mov or a PNG sequence (a directory ending in '/') "
                      "for transparent frames");
  switch (format) {
    case VideoFormat::Mp4: {
      Mp4Options m;
      m.width = o.width, m.height = o.height, m.fps = o.fps, m.crf = o.crf, m.preset = o.preset;
      return makeMp4Sink(path, m);
    }
    case VideoFormat::Gif: return makeGifSink(path, o);
    case VideoFormat::WebM:
    case VideoFormat::Mov: return makeEncodedSink(path, format, o);
  }
  throw EncodeError("unknown video format");
}

}  // namespace ambient::output
