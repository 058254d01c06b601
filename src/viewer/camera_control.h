#pragma once
// Camera control: pan (drag) and zoom about the cursor (wheel) on the picture, as the [view]
// keys of a fixed camera (camera = "fixed", center, span), so that `render` of a saved scene
// shows the same region. Works from the panel the last frame drew, whatever camera made it.
#include <string>
#include <utility>
#include <vector>

#include "viz/frame.h"

namespace ambient::viewer {

struct CameraView {
  double cx = 0, cy = 0;  // centre, world units of the view frame
  double span = 1;        // world units visible vertically
};

// the region `panel` shows
CameraView cameraOf(const viz::Panel& panel);
// moved by a drag of (dx, dy) px: the world under the cursor follows it
CameraView panned(const CameraView& c, const viz::Panel& panel, float dx_px, float dy_px);
// zoomed by `factor` (> 1 zooms in) keeping the world point under (x, y) px fixed
CameraView zoomed(const CameraView& c, const viz::Panel& panel, float x_px, float y_px, double factor);
// the --set keys of a fixed camera showing `c`
std::vector<std::pair<std::string, std::string>> cameraKeys(const CameraView& c);

}  // namespace ambient::viewer
