# the systems, one folder each (beanie, vortex, ...): model parts, sections, views and the one
# registration of each; above study, below the front-ends. Linked whole (WHOLE_ARCHIVE): the
# registrations run at start-up, and nothing else refers to their objects.
file(GLOB_RECURSE systems_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ambient_systems_objects STATIC ${systems_sources})
ambient_warnings(ambient_systems_objects)
target_include_directories(ambient_systems_objects PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ambient_systems_objects PUBLIC ambient_study ambient_viz ambient_scene ambient_sim)
add_library(ambient_systems INTERFACE)
target_link_libraries(ambient_systems INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,ambient_systems_objects>")
