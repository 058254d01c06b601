// The session core's frames: the picture at the playhead built from the history (outside its
// lock), for the view at its size and as a still at the scene's [render] size.
#include <cmath>

#include "viewer/session_core.h"

namespace ambient::viewer {

void SessionCore::resetPictures() { picture_.picture.reset(); }

void SessionCore::preparePicture(int width, int height) {
  picture_width_ = width;
  picture_height_ = height;
  if (!picture_.picture || picture_.picture->width() != width || picture_.picture->height() != height)
    picture_ = PictureSlot{makePicture(spec_, width, height), history_.status().dropped};
}

std::optional<viz::Frame> SessionCore::frameOf(PictureSlot& slot, int width, int height, long& shown) {
  // the sample at the playhead of the current generation; a picture starts again when the cap
  // dropped samples it was given (it takes samples that only grow)
  std::optional<viz::Frame> frame;
  history_.read([&](const HistoryData& h) {
    if (h.status.generation != generation_) return;
    const long k = playback_->sampleIndex(h.status.samples);
    const long want = static_cast<long>(std::floor(playback_->time() / playback_->timeline().sampleInterval() + 1e-6));
    if (k < 0 || (k < want && !h.status.complete) || h.samples.empty()) return;
    if (!slot.picture || slot.first != h.status.dropped || slot.picture->width() != width || slot.picture->height() != height)
      slot = PictureSlot{makePicture(spec_, width, height), h.status.dropped};
    const long i = std::max(k - h.status.dropped, 0L);
    frame = slot.picture->frame(h.samples, i);
    shown = i + h.status.dropped;
  });
  return frame;
}

std::optional<viz::Frame> SessionCore::pictureFrame(int width, int height) {
  picture_width_ = width;
  picture_height_ = height;
  long shown = -1;
  std::optional<viz::Frame> frame = frameOf(picture_, width, height, shown);
  if (!frame || frame->panels.empty()) return std::nullopt;
  // the main panel's geometry is what the camera and the pointer work on
  shown_panel_ = frame->panels.front();
  shown_panel_->items.clear();
  shown_sample_ = shown;
  shown_generation_ = generation_;
  return frame;
}

std::optional<viz::Frame> SessionCore::stillFrame() {
  long shown = -1;
  waitForPlayhead(60);
  std::optional<viz::Frame> frame = frameOf(still_, spec_.render.width, spec_.render.height, shown);
  if (!frame || frame->panels.empty()) return std::nullopt;
  return frame;
}

}  // namespace ambient::viewer
