# CLI tests: the real `ambient` binary as a user meets it, one bash script per area (see
# lib.sh). Each runs in its own directory under cli_out/ and is labelled `cli`; a script exits
# 77 (skipped) when a tool it needs (ffprobe, ffmpeg) is missing.
set(ambient_cli_dir ${CMAKE_CURRENT_LIST_DIR})
# a sanitized build runs several times slower (the figure tests simulate sweeps three times)
if(AMBIENT_SANITIZE)
  set(ambient_cli_timeout 900)
else()
  set(ambient_cli_timeout 300)
endif()

# ambient_cli(NAME script.sh [args...]): bash script.sh AMBIENT SOURCE_DIR WORK_DIR args...
function(ambient_cli name script)
  add_test(NAME cli_${name}
           COMMAND bash ${ambient_cli_dir}/${script} $<TARGET_FILE:ambient> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_out/${name} ${ARGN})
  set_tests_properties(cli_${name} PROPERTIES LABELS cli TIMEOUT ${ambient_cli_timeout} SKIP_RETURN_CODE 77)
endfunction()

ambient_cli(bad_input bad_input.sh)
ambient_cli(help_version help_version.sh)
# src/'s layers include only lower ones, and no headers include in a loop (no binary needed)
ambient_cli(layering layering.sh)
ambient_cli(simulate_csv simulate_csv.sh)
ambient_cli(render_outputs render_outputs.sh)
# GIF, WebM, MOV, --transparent and --quality, decoded back with ffprobe/ffmpeg
ambient_cli(video_formats video_formats.sh)
# a video in frame ranges joined by stream copy (ambient concat)
ambient_cli(concat concat.sh)
# sweeps in shards, merged byte-identical to one machine (ambient sweep --shard, merge)
ambient_cli(sweep_shards sweep_shards.sh)
ambient_cli(compare_images compare_images.sh)
ambient_cli(sweep_animation sweep_animation.sh)
ambient_cli(scene_keys_doc scene_keys_doc.sh)
ambient_cli(misleading_messages misleading_messages.sh)
ambient_cli(ignored_options ignored_options.sh)
ambient_cli(colour_names colour_names.sh)
ambient_cli(limits limits.sh)
# long runs: simulate and sweep them, render and view refuse their frames
ambient_cli(long_runs long_runs.sh)
# every scene key with extreme and malformed values through render --set: exit 0, 2 or 3 only
ambient_cli(extreme_values extreme_values.sh)
# ~630 process starts: minutes on a loaded machine
math(EXPR ambient_extreme_timeout "${ambient_cli_timeout} * 3")
set_tests_properties(cli_extreme_values PROPERTIES TIMEOUT ${ambient_extreme_timeout})
ambient_cli(faults faults.sh)
# vector figures: SCENE, the lowest PSNR (dB) of the pdftoppm raster against the PNG, labels
ambient_cli(vector_fig3_5 vector_figure.sh fig3_5_frequency_response 28
            "drive frequency ω" "mean forward speed ξ" "Frequency response")
ambient_cli(vector_fig3_6 vector_figure.sh fig3_6_frequency_response_params 28
            "drive frequency ω" "mean forward speed ξ" "B = 0.5, k = 2")
ambient_cli(vector_fig4_3 vector_figure.sh fig4_3_mass_ratio 28 "M/m" "heading difference" "θ")
ambient_cli(vector_fig5_7 vector_figure.sh fig5_7_pd_control 28
            "position of the cylinder" "path with Kd = 6" "tuned, Kd = 6")
ambient_cli(vector_errors vector_errors.sh)
# a signal during a long render: SIGNAL, how many in a row, output kind
ambient_cli(sigint_mp4 interrupt.sh INT 1 mp4)
ambient_cli(sigterm_mp4 interrupt.sh TERM 1 mp4)
ambient_cli(sigint_twice_mp4 interrupt.sh INT 2 mp4)
ambient_cli(sigterm_twice_mp4 interrupt.sh TERM 2 mp4)
ambient_cli(sigint_png_sequence interrupt.sh INT 1 png)
ambient_cli(sigint_twice_png_sequence interrupt.sh INT 2 png)
# the interactive window under Xvfb (skipped without xvfb-run, xdotool or ImageMagick)
ambient_cli(view_window view_window.sh)
set_tests_properties(cli_view_window PROPERTIES LABELS "cli;viewer")
# the window stops on the first SIGINT / SIGTERM, playing or paused
ambient_cli(view_signals view_signals.sh)
set_tests_properties(cli_view_signals PROPERTIES LABELS "cli;viewer")
# a signal in every other long phase: SIGNAL, phase (stop.sh)
foreach(phase simulate sweep figure still sweep-video)
  ambient_cli(sigint_${phase} stop.sh INT ${phase})
  ambient_cli(sigterm_${phase} stop.sh TERM ${phase})
endforeach()
# `ambient serve` started with bad input (the server itself: tests/browser, label serve)
ambient_cli(serve_cli serve_cli.sh)
set_tests_properties(cli_serve_cli PROPERTIES LABELS "cli;serve")
ambient_cli(snapshot snapshot.sh)
ambient_cli(package package.sh)
