#pragma once
// The ImGui lock is the render layer's (render/imgui_lock.h); this name stays for the
// session's files until they include that header themselves.
#include "render/imgui_lock.h"

namespace ambient::viewer {

using render::imguiLock;

}  // namespace ambient::viewer
