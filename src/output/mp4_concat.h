#pragma once
// Joining MP4 parts into one video without re-encoding (`ambient concat`): the parts of a video
// rendered in frame ranges on several machines (`ambient render --frames A:B`, `ambient cluster
// render`) become one H.264 stream by stream copy, with continuous timestamps and the index at
// the front (faststart). This header includes only std.
#include <stdexcept>
#include <string>
#include <vector>

#include "output/sink.h"

namespace ambient::output {

// A part that cannot be joined: not a video ambient can copy, or not like the first part
// (codec, size, frame rate, encoder parameters). The message names the part and what differs.
class ConcatInputError : public EncodeError {
 public:
  using EncodeError::EncodeError;
};

struct ConcatResult {
  long frames = 0;              // in the joined video
  std::vector<long> part_frames;  // per part, in order
};

// Writes `parts` in order as one MP4 at `path` (through a temporary file renamed at the end;
// nothing is left on failure). Every part must hold one H.264 video stream with the first
// part's size, time base, frame rate and codec parameters (SPS/PPS), and start with a key
// frame. Throws ConcatInputError for a bad part, EncodeError for a failure to write.
ConcatResult concatMp4(const std::vector<std::string>& parts, const std::string& path);

}  // namespace ambient::output
