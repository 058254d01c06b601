#pragma once
// Shared layout of the panels: where each window starts, and how a widget reports its
// rectangle to the session (scripted input aims at it).
#include <imgui.h>

#include <string>

#include "viewer/session.h"

namespace ambient::viewer {

// Places the next window at (x, y) px with size w × h, on first use and again after the image
// was resized; a negative x or y counts from the right or bottom edge.
void placeWindow(const Session& session, float x, float y, float w, float h);
// The rectangle of the last item, in image px, under `key`.
void noteItem(Session& session, const std::string& key);
// The rectangle of the current window (title bar included), in image px, under `key`.
void noteWindow(Session& session, const std::string& key);

}  // namespace ambient::viewer
