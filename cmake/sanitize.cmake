# AMBIENT_SANITIZE=ON: every target of the project (libraries, ambient, tests) with AddressSanitizer
# and UndefinedBehaviorSanitizer; any undefined behaviour aborts (no recovery), so a test fails
# instead of printing a warning nobody reads. -O2: the physics tests are Eigen code, which at
# -O1 ran 30 times slower than Release under ASan (a 15 s test took 7 minutes). -g1: line tables
# only, so reports name file and line while the build and its links (full -g made a 260 MB
# binary of Eigen's and Boost's debug information) stay fast enough for CI; frame pointers keep
# the stacks whole. Code compiled under it sees AMBIENT_SANITIZE, e.g. to skip a test that replaces malloc
# (ASan owns malloc) or to leave glibc's allocator untuned. See docs/testing.md, "Sanitizers".
option(AMBIENT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(AMBIENT_SANITIZE)
  set(ambient_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined
                             -fno-omit-frame-pointer)
  add_compile_options(${ambient_sanitize_flags} -O2 -g1)
  add_link_options(${ambient_sanitize_flags})
  add_compile_definitions(AMBIENT_SANITIZE=1)
endif()
