// The viewer's way of drawing (render_target.h): the scene into a viewport of an offscreen
// target, the caller's own ImGui panel over it in the same GL context, one read back.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <cstring>

#include "pixel_frame.h"
#include "render/offscreen_renderer.h"
#include "render/offscreen_target.h"
#include "render/renderer.h"

namespace ambient::render {
namespace {

using namespace pixel_test;

// the scene: a red square, a translucent stroke, a text item (the renderer's own ImGui)
viz::Frame scene() {
  viz::Frame f = pixelFrame();
  f.panels[0].items.push_back(viz::Polygon{{{4, 30}, {20, 30}, {20, 44}, {4, 44}}, kRed});
  viz::Polyline l;
  l.points = {{6, 6}, {58, 18}, {40, 24}};
  l.color = {0, 0, 1, 0.6f};
  l.width_px = 3;
  f.panels[0].items.push_back(l);
  viz::Text t;
  t.text = "scene";
  t.pos = {30, 40};
  f.panels[0].items.push_back(t);
  return f;
}

TEST(Compose, CallersImGuiPanelOverTheSceneInOneReadBack) {
  constexpr int kTW = 160, kTH = 100, kX = 90, kTop = 30;  // the scene on the right
  const image::Image alone = renderer().draw(scene());

  OffscreenTarget target({kTW, kTH, 0});
  Renderer renderer;
  // the caller's UI: its own ImGui context and OpenGL 3 backend in the target's context
  ImGuiContext* ui = ImGui::CreateContext();
  ImGui::SetCurrentContext(ui);
  ImGui::GetIO().IniFilename = nullptr;
  ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));

  // a frame of the viewer: the window's background, the scene, a panel on the left, the
  // read back
  viz::Frame window;
  window.width = kTW;
  window.height = kTH;
  window.background = {0.5f, 0.5f, 0.5f, 1};
  renderer.draw(window, target);
  renderer.draw(scene(), target, Viewport::fromTop(kX, kTop, kW, kH, kTH));
  ASSERT_EQ(ImGui::GetCurrentContext(), ui);
  ImGui::GetIO().DisplaySize = ImVec2(kTW, kTH);
  ImGui::GetIO().DeltaTime = 1.0f / 30;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(80, kTH));
  ImGui::Begin("Playback", nullptr, ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextUnformatted("t = 1.0 s");
  ImGui::End();
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  image::Image both(kTW, kTH);
  target.readPixels(both.rgba.data());

  // the scene is where the viewport put it, unchanged by the panel
  for (int y = 0; y < kH; ++y)
    ASSERT_EQ(std::memcmp(both.pixel(kX, kTop + y), alone.pixel(0, y), kW * 4), 0) << "scene row " << y;
  // the panel is drawn over the window's grey (128): ImGui's dark window background
  EXPECT_LT(both.pixel(40, 60)[0], 60);
  EXPECT_EQ(both.pixel(85, 60)[0], 128);  // between the panel and the scene: the window

  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(ui);
}

}  // namespace
}  // namespace ambient::render
