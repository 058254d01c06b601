#pragma once
// Every video the renderer writes, chosen by the output's extension: MP4 (H.264, mp4_sink.h),
// GIF (one palette for the whole clip, looping), WebM (VP9) and MOV (ProRes). WebM and MOV
// keep the frames' alpha when asked (VP9 yuva420p, ProRes 4444 yuva444p10le), for overlays on
// slides. This header includes only image/ and std.
#include <memory>
#include <optional>
#include <string>

#include "output/sink.h"

namespace ambient::output {

enum class VideoFormat { Mp4, Gif, WebM, Mov };

// the format a path's extension names (.mp4, .gif, .webm, .mov; case-sensitive), if any
std::optional<VideoFormat> videoFormatOf(const std::string& path);
// "MP4 (H.264)", "GIF", "WebM (VP9)", "MOV (ProRes)"
const char* videoFormatName(VideoFormat format);
// whether the format can keep an alpha channel
bool videoFormatHasAlpha(VideoFormat format);

struct VideoOptions {
  int width = 0, height = 0;        // px; even for MP4, WebM and MOV
  int fps = 30;                     // frames per second
  int crf = 20;                     // quality on x264's scale (0..51, lower is better): MP4 as
                                    // is, WebM mapped onto VP9's 0..63
  std::string preset = "veryfast";  // x264's preset (MP4), or how hard VP9 works: ultrafast ..
                                    // veryfast are its realtime speeds, faster and slower its good ones
  bool alpha = false;               // keep the frames' alpha (straight): WebM and MOV only
};

// A sink for `format` at `path`, written beside it under a temporary name and renamed when
// finish() completes (nothing is left on abort or failure). Frames must be options.width x
// options.height with straight alpha. Throws EncodeError for a size the codec refuses, alpha
// in a format without it, a codec missing from this libavcodec, or an unwritable directory.
std::unique_ptr<FrameSink> makeVideoSink(const std::string& path, VideoFormat format, const VideoOptions& options);

// the GIF sink (gif_sink.cpp): frames stored as RGB in a temporary file beside the output
// while their colours are counted; finish() cuts the palette and encodes
std::unique_ptr<FrameSink> makeGifSink(const std::string& path, const VideoOptions& options);
// WebM or MOV (encoded_sink.cpp): converted and encoded on its own thread behind a queue
std::unique_ptr<FrameSink> makeEncodedSink(const std::string& path, VideoFormat format, const VideoOptions& options);

}  // namespace ambient::output
