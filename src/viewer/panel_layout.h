#pragma once
// Shared layout of the panels: where each window starts, and how a widget reports its
// rectangle to the view's state (scripted input aims at it).
#include <imgui.h>

#include <string>

#include "viewer/session_core.h"
#include "viewer/view_state.h"

namespace ambient::viewer {

// Places the next window at (x, y) px with size w × h, on first use and again after the image
// was resized; a negative x or y counts from the right or bottom edge.
void placeWindow(const ViewState& view, float x, float y, float w, float h);
// The rectangle of the last item, in image px, under `key`.
void noteItem(ViewState& view, const std::string& key);
// The rectangle of the current window (title bar included), in image px, under `key`.
void noteWindow(ViewState& view, const std::string& key);

}  // namespace ambient::viewer
