// The renderer's ImGui context never stays current: a caller (a viewer with its own panels)
// finds its own ImGui context current after creating, drawing with and destroying renderers.
#include <gtest/gtest.h>
#include <imgui.h>

#include "pixel_frame.h"
#include "render/offscreen_renderer.h"

namespace ambient::render {
namespace {

using namespace pixel_test;

// a frame that needs the text layer: a text item and the overlay
viz::Frame textFrame() {
  viz::Frame f = pixelFrame();
  viz::Text t;
  t.text = "x";
  t.pos = {10, 30};
  f.panels[0].items.push_back(t);
  f.overlay = {true, "state", {"t = 0.5 s"}, {0, 0}, 12};
  return f;
}

TEST(ImGuiContext, CallersContextIsCurrentAfterEveryUse) {
  ImGuiContext* mine = ImGui::CreateContext();
  ImGui::SetCurrentContext(mine);
  ImGui::GetIO().DisplaySize = ImVec2(123, 45);
  {
    OffscreenRenderer r(RenderOptions{kW, kH, 0});
    EXPECT_EQ(ImGui::GetCurrentContext(), mine) << "after creating a renderer";
    const image::Image img = r.draw(textFrame());
    EXPECT_EQ(ImGui::GetCurrentContext(), mine) << "after drawing with an overlay";
    // the frame did draw its text (the overlay's box darkens the top-left corner)
    EXPECT_LT(img.pixel(9, 9)[0], 200);
    r.draw(textFrame());
    EXPECT_EQ(ImGui::GetCurrentContext(), mine) << "after a second frame";
  }
  EXPECT_EQ(ImGui::GetCurrentContext(), mine) << "after destroying the renderer";
  EXPECT_EQ(ImGui::GetIO().DisplaySize.x, 123);  // the caller's settings are its own
  EXPECT_EQ(ImGui::GetIO().DisplaySize.y, 45);
  ImGui::DestroyContext(mine);
}

TEST(ImGuiContext, NoContextStaysNoContext) {
  ImGui::SetCurrentContext(nullptr);
  renderer().draw(textFrame());
  EXPECT_EQ(ImGui::GetCurrentContext(), nullptr);
  OffscreenRenderer r(RenderOptions{kW, kH, 0});
  EXPECT_EQ(ImGui::GetCurrentContext(), nullptr);
}

}  // namespace
}  // namespace ambient::render
