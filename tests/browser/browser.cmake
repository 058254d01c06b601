# Browser tests of `ambient serve` (label serve): node scripts in tests/browser driving
# Debian's chromium through playwright-core (scripts/test runs npm ci there), and a raw-socket
# robustness client. Each exits 77 (skipped) when node, chromium or the modules are missing.
set(ambient_browser_dir ${CMAKE_CURRENT_LIST_DIR})
find_program(AMBIENT_NODE node)

# ambient_browser(NAME script.mjs [args...]): node script.mjs AMBIENT SOURCE_DIR WORK_DIR args...
function(ambient_browser name script)
  if(AMBIENT_NODE)
    add_test(NAME serve_${name}
             COMMAND ${AMBIENT_NODE} ${ambient_browser_dir}/${script} $<TARGET_FILE:ambient> ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/serve_out/${name} ${ARGN})
  else()
    add_test(NAME serve_${name} COMMAND sh -c "echo skipped: node is not installed; exit 77")
  endif()
  set_tests_properties(serve_${name} PROPERTIES LABELS serve TIMEOUT 180 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endfunction()

ambient_browser(page serve_page.mjs)
ambient_browser(robustness serve_robustness.mjs)
ambient_browser(h264 serve_h264.mjs)
ambient_browser(hostile serve_hostile.mjs)
ambient_browser(abuse serve_abuse.mjs)
ambient_browser(restart serve_restart.mjs)
ambient_browser(snapshot_report snapshot_report.mjs)
