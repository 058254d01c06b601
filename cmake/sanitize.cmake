# AMBIENT_SANITIZE=ON: every target of the project (libraries, ambient, tests) with AddressSanitizer
# and UndefinedBehaviorSanitizer; any undefined behaviour aborts (no recovery), so a test fails
# instead of printing a warning nobody reads. -O1 -g keeps the reports readable and the tests fast
# enough. Code compiled under it sees AMBIENT_SANITIZE, e.g. to skip a test that replaces malloc
# (ASan owns malloc) or to leave glibc's allocator untuned. See docs/testing.md, "Sanitizers".
option(AMBIENT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(AMBIENT_SANITIZE)
  set(ambient_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined
                             -fno-omit-frame-pointer)
  add_compile_options(${ambient_sanitize_flags} -O1 -g)
  add_link_options(${ambient_sanitize_flags})
  add_compile_definitions(AMBIENT_SANITIZE=1)
endif()
