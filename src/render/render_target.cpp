// RenderTarget's process-wide epoch counter: see render_target.h.
#include "render/render_target.h"

#include <atomic>

namespace ambient::render {

uint64_t RenderTarget::newEpoch() {
  static std::atomic<uint64_t> next{1};
  return next.fetch_add(1);
}

}  // namespace ambient::render
