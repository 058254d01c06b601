# Runs at build time (cmake -P): turns every file in SHADER_DIR into an entry of a
# name -> source table in OUTPUT, so the binary carries its shaders and runs from any directory.
file(GLOB shader_files ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag ${SHADER_DIR}/*.glsl)
list(SORT shader_files)
set(body "")
foreach(path ${shader_files})
  get_filename_component(name ${path} NAME)
  file(READ ${path} text)
  string(APPEND body "    {\"${name}\", R\"ambient_shader(${text})ambient_shader\"},\n")
endforeach()
file(WRITE ${OUTPUT}.tmp
"// generated from shaders/ by cmake/embed_shaders.cmake; do not edit\n"
"#include \"render/shader_sources.h\"\n"
"namespace ambient::render {\n"
"const std::map<std::string, std::string>& shaderSources() {\n"
"  static const std::map<std::string, std::string> table = {\n${body}  };\n"
"  return table;\n}\n}  // namespace ambient::render\n")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
