# OpenGL 3.3 core through OSMesa: the only layer that calls gl*

# Dear ImGui's OpenGL 3 backend, built from the source file Debian's libimgui-dev ships;
# GL entry points come from libOSMesa (GL_GLEXT_PROTOTYPES), not ImGui's own loader
set(imgui_backend /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
add_library(ambient_imgui_gl3 STATIC ${imgui_backend})
target_compile_definitions(ambient_imgui_gl3 PUBLIC IMGUI_IMPL_OPENGL_LOADER_CUSTOM GL_GLEXT_PROTOTYPES)
target_compile_options(ambient_imgui_gl3 PRIVATE "SHELL:-include GL/gl.h" "SHELL:-include GL/glext.h" -w)
target_include_directories(ambient_imgui_gl3 PUBLIC /usr/include/imgui/backends)
target_link_libraries(ambient_imgui_gl3 PUBLIC PkgConfig::IMGUI PkgConfig::OSMESA)

ambient_layer(ambient_render)
# shaders/ embedded at build time into a name -> source table
ambient_embed_files(ambient_render ${PROJECT_SOURCE_DIR}/shaders render/shader_sources.h ambient::render::shaderSources
                    *.vert *.frag *.glsl)
target_compile_definitions(ambient_render PRIVATE GL_GLEXT_PROTOTYPES)
target_link_libraries(ambient_render PUBLIC ambient_viz ambient_image
                      PRIVATE ambient_font ambient_imgui_gl3 PkgConfig::OSMESA PkgConfig::IMGUI)
