#pragma once
// Dear ImGui's current context is one global of the library (Debian's build has no
// thread-local GImGui), which this layer's text and UI layers switch (current_imgui.h). So
// two threads that use ImGui at once (a session's panels, and the text layer of a renderer
// on a video export thread) corrupt each other's state. This lock guards that global: a
// CurrentImGui holds it while its context is current, and a front-end holds it around
// every use of ImGui or of a renderer from its threads (recursive: nested uses on one thread
// are fine).
#include <mutex>

namespace ambient::render {

std::recursive_mutex& imguiLock();

}  // namespace ambient::render
