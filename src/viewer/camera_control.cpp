// Pan and zoom as fixed-camera keys.
#include "viewer/camera_control.h"

#include "viewer/edits.h"

namespace ambient::viewer {
namespace {

// world units per pixel at the zoom of `c` (the views keep the aspect: the same on both axes)
double unitsPerPixel(const CameraView& c, const viz::Panel& p) { return c.span / (p.viewport.h > 0 ? p.viewport.h : 1); }

}  // namespace

CameraView cameraOf(const viz::Panel& p) {
  return {0.5 * (p.world.xmin + p.world.xmax), 0.5 * (p.world.ymin + p.world.ymax), p.world.ymax - p.world.ymin};
}

CameraView panned(const CameraView& c, const viz::Panel& p, float dx_px, float dy_px) {
  // y grows down in pixels and up in the world
  const double u = unitsPerPixel(c, p);
  return {c.cx - dx_px * u, c.cy + dy_px * u, c.span};
}

CameraView zoomed(const CameraView& c, const viz::Panel& p, float x_px, float y_px, double factor) {
  // the cursor's offset from the viewport centre, in world units at the current zoom
  const double u = unitsPerPixel(c, p);
  const double ox = (x_px - (p.viewport.x + 0.5 * p.viewport.w)) * u;
  const double oy = -(y_px - (p.viewport.y + 0.5 * p.viewport.h)) * u;
  const double keep = 1 - 1 / factor;  // share of the offset the centre moves towards the cursor
  return {c.cx + ox * keep, c.cy + oy * keep, c.span / factor};
}

std::vector<std::pair<std::string, std::string>> cameraKeys(const CameraView& c) {
  return {{"view.camera", "\"fixed\""},
          {"view.center", "[" + formatNumber(c.cx) + ", " + formatNumber(c.cy) + "]"},
          {"view.span", formatNumber(c.span)}};
}

}  // namespace ambient::viewer
