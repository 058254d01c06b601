# the desktop front-end of the session: a GLFW window that shows the session's images and
# sends it the input (GL entry points through glfwGetProcAddress, never the OSMesa ones)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
ambient_layer(ambient_window)
target_link_libraries(ambient_window PUBLIC ambient_frontend ambient_viewer PRIVATE PkgConfig::GLFW Threads::Threads)
