#pragma once
// The shaders in shaders/, embedded at build time (see cmake/embed_files.cmake).
#include <map>
#include <string>

namespace ambient::render {

// File name (e.g. "polyline.vert") -> GLSL source without a #version line.
const std::map<std::string, std::string>& shaderSources();

}  // namespace ambient::render
