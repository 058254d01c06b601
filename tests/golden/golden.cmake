# Golden-image tests: the real CLI on real scene files at fixed times, compared with the PNGs
# in tests/golden/ (see golden_check.cpp). One line per case:
#   ambient_golden(NAME n SCENE file.toml AT t SIZE WxH [MAX_ABS a] [MAX_FRACTION f] [ARGS ...])
# Defaults: a pixel fails if a channel differs by more than 2; a case fails if more than 0.05 %
# of its pixels fail. Loosen per case only, with the reason beside it.
# Update: AMBIENT_UPDATE_GOLDEN=1 ctest -L golden, then look at every changed image.
add_executable(golden_check ${CMAKE_CURRENT_LIST_DIR}/golden_check.cpp)
target_link_libraries(golden_check PRIVATE ambient_image)
target_include_directories(golden_check PRIVATE ${PROJECT_SOURCE_DIR}/src)

function(ambient_golden)
  cmake_parse_arguments(G "" "NAME;SCENE;AT;SIZE;MAX_ABS;MAX_FRACTION" "ARGS" ${ARGN})
  if(NOT G_MAX_ABS)
    set(G_MAX_ABS 2)
  endif()
  if(NOT G_MAX_FRACTION)
    set(G_MAX_FRACTION 0.0005)
  endif()
  string(REPLACE "x" ";" size ${G_SIZE})
  list(GET size 0 width)
  list(GET size 1 height)
  set(render_args ${PROJECT_SOURCE_DIR}/scenes/${G_SCENE} --width ${width} --height ${height})
  if(DEFINED G_AT AND NOT G_AT STREQUAL "")
    list(APPEND render_args --at ${G_AT})
  endif()
  add_test(NAME golden_${G_NAME}
           COMMAND golden_check $<TARGET_FILE:ambient> ${G_NAME} ${PROJECT_SOURCE_DIR}/tests/golden
                   ${CMAKE_CURRENT_BINARY_DIR}/golden_out ${G_MAX_ABS} ${G_MAX_FRACTION}
                   -- ${render_args} ${G_ARGS})
  set_tests_properties(golden_${G_NAME} PROPERTIES LABELS golden)
endfunction()

# the default scene at the start, mid-wiggle and after it has straightened out
ambient_golden(NAME beanie_passive_t0 SCENE beanie_passive.toml AT 0 SIZE 480x270)
ambient_golden(NAME beanie_passive_t5 SCENE beanie_passive.toml AT 5 SIZE 480x270)
ambient_golden(NAME beanie_passive_t12_5 SCENE beanie_passive.toml AT 12.5 SIZE 480x270)
ambient_golden(NAME beanie_passive_t30 SCENE beanie_passive.toml AT 30 SIZE 480x270)

# figures: a time series, the frequency-response sweep with its band, paths beside headings
ambient_golden(NAME fig3_3_passive_momenta SCENE fig3_3_passive_momenta.toml SIZE 640x400)
ambient_golden(NAME fig3_5_frequency_response SCENE fig3_5_frequency_response.toml SIZE 640x400)
ambient_golden(NAME fig4_2_entrainment SCENE fig4_2_entrainment.toml SIZE 900x380)

# flow fields: normalized arrows around the cylinder, vortices by sign, trails
ambient_golden(NAME fig5_3_ejection_flow SCENE fig5_3_ejection_flow.toml SIZE 900x340)
ambient_golden(NAME fig5_4_impact_t7 SCENE fig5_4_impact_flow.toml AT 7 SIZE 480x270)

# the third system, src/systems/sleigh/: its own layers (track, sleigh) after its push, and its figure
ambient_golden(NAME sleigh_t8 SCENE sleigh.toml AT 8 SIZE 480x270)
ambient_golden(NAME sleigh_figure SCENE sleigh.toml SIZE 640x400)
