#pragma once
// Process-wide malloc settings for rendering, made once at the start of main().

namespace ambient::app {

// Keeps large buffers (8 MB frames, llvmpipe's colour and depth buffers) in the heap instead
// of fresh mmaps, and backs the main thread's heap with transparent huge pages where the
// kernel offers them (THP "madvise" or "always") and overcommit is not strict. Best effort:
// otherwise only the mallopt settings apply.
void tuneAllocator();

}  // namespace ambient::app
