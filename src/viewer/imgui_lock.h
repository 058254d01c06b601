#pragma once
// Dear ImGui's current context is one global of the library (Debian's build has no
// thread-local GImGui), so two threads that use ImGui at once (the session's panels, and the
// text layer of a renderer on the video export thread) corrupt each other's state. Every use
// of ImGui or of a renderer by the viewer's threads holds this lock (recursive: nested uses
// on one thread are fine).
#include <mutex>

namespace ambient::viewer {

std::recursive_mutex& imguiLock();

}  // namespace ambient::viewer
