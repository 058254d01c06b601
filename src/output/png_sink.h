#pragma once
// PNG sinks: one still, or a numbered sequence encoded on parallel worker threads.
#include <memory>
#include <string>

#include "image/png.h"
#include "output/sink.h"

namespace ambient::output {

// A single still at `path` (PngLevel::Small). write() keeps the one frame (a second frame
// throws EncodeError); finish() writes it via a temporary file and rename and throws
// EncodeError if no frame came or the file cannot be written; abort() writes nothing.
std::unique_ptr<FrameSink> makePngSink(const std::string& path);

// Frames written as `directory/<pattern formatted with the frame index>`, created if needed
// (throws EncodeError if it cannot be). `pattern` must hold exactly one integer conversion
// such as %d or %05d (other '%' must be written %%). `threads` workers (at least 1) encode
// behind a bounded queue of 2 x threads frames, so write() blocks when they fall behind. Each
// file goes through a temporary name and a rename. An encoding error is rethrown as
// EncodeError from the next write() or finish(). abort() drops queued frames and lets the
// frames in progress complete, so no temporary file remains (finished frames stay).
std::unique_ptr<FrameSink> makePngSequenceSink(const std::string& directory,
                                               image::PngLevel level = image::PngLevel::Fast,
                                               int threads = 2,
                                               std::string pattern = "frame_%05d.png");

// The file name `pattern` gives for `index` (as used by the sequence sink). Throws EncodeError
// for a pattern without exactly one integer conversion.
std::string formatFrameName(const std::string& pattern, int index);

}  // namespace ambient::output
