// ImGui without a window (as example_null): display size, time step and input set by hand.
#include "viewer/ui_context.h"

#include <imgui.h>

#include "font/embedded_font.h"

namespace ambient::viewer {
namespace {

constexpr float kFontPx = 15;  // panel text at ui_scale 1

// Latin-1, Greek, arrows and math operators (units, ω, ξ, ≥)
constexpr ImWchar kGlyphRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x2044,
                                    0x2190, 0x21FF, 0x2200, 0x22FF, 0};

}  // namespace

UiContext::UiContext(float ui_scale) {
  IMGUI_CHECKVERSION();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ctx_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(ctx_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.ConfigInputTextCursorBlink = false;  // the same pixels for the same input

  // the keys ImGui's widgets need, in our Key numbering
  const std::pair<ImGuiKey_, Key> map[] = {
      {ImGuiKey_Tab, Key::Tab},         {ImGuiKey_LeftArrow, Key::Left}, {ImGuiKey_RightArrow, Key::Right},
      {ImGuiKey_UpArrow, Key::Up},      {ImGuiKey_DownArrow, Key::Down}, {ImGuiKey_PageUp, Key::PageUp},
      {ImGuiKey_PageDown, Key::PageDown}, {ImGuiKey_Home, Key::Home},    {ImGuiKey_End, Key::End},
      {ImGuiKey_Insert, Key::Insert},   {ImGuiKey_Delete, Key::Delete},  {ImGuiKey_Backspace, Key::Backspace},
      {ImGuiKey_Space, Key::Space},     {ImGuiKey_Enter, Key::Enter},    {ImGuiKey_Escape, Key::Escape},
      {ImGuiKey_KeyPadEnter, Key::Enter}, {ImGuiKey_A, Key::A},          {ImGuiKey_C, Key::C},
      {ImGuiKey_V, Key::V},             {ImGuiKey_X, Key::X},            {ImGuiKey_Y, Key::Y},
      {ImGuiKey_Z, Key::Z}};
  for (const auto& [imgui_key, key] : map) io.KeyMap[imgui_key] = static_cast<int>(key);

  // DejaVu Sans from the binary, at the display's scale
  ImFontConfig cfg;
  cfg.FontDataOwnedByAtlas = false;
  cfg.OversampleH = 1;
  cfg.OversampleV = 1;
  ImFont* font = io.Fonts->AddFontFromMemoryTTF(const_cast<unsigned char*>(font::embeddedFontData()),
                                                font::embeddedFontSize(), kFontPx * ui_scale, &cfg,
                                                kGlyphRanges);
  if (!font) io.Fonts->AddFontDefault();
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // builds the atlas

  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 4;
  style.Colors[ImGuiCol_WindowBg].w = 0.9f;
  style.ScaleAllSizes(ui_scale);
  ImGui::SetCurrentContext(previous);
}

UiContext::~UiContext() { ImGui::DestroyContext(ctx_); }

void UiContext::makeCurrent() const { ImGui::SetCurrentContext(ctx_); }

void UiContext::handle(const InputEvent& event) {
  makeCurrent();
  ImGuiIO& io = ImGui::GetIO();
  if (const auto* m = std::get_if<MouseMove>(&event)) io.MousePos = ImVec2(m->x, m->y);
  else if (const auto* b = std::get_if<MouseButton>(&event)) {
    if (b->button < 0 || b->button >= 3) return;
    mouse_down_[b->button] = b->down;
    if (b->down) mouse_latch_[b->button] = true;
    else released_since_frame_ = true;
  } else if (const auto* w = std::get_if<Wheel>(&event)) {
    io.MouseWheel += w->dy;
    io.MouseWheelH += w->dx;
  } else if (const auto* k = std::get_if<KeyEvent>(&event)) {
    const int i = static_cast<int>(k->key);
    key_down_[i] = k->down;
    if (k->down) key_latch_[i] = true;
  } else if (const auto* mods = std::get_if<Modifiers>(&event)) {
    io.KeyCtrl = mods->ctrl;
    io.KeyShift = mods->shift;
    io.KeyAlt = mods->alt;
    io.KeySuper = mods->super;
  } else if (const auto* t = std::get_if<TextInput>(&event)) {
    io.AddInputCharacter(t->codepoint);
  }
}

void UiContext::newFrame(int width, int height, double dt_s) {
  makeCurrent();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = dt_s > 1e-4 ? static_cast<float>(dt_s) : 1e-4f;
  released_since_frame_ = false;
  // a press seen since the last frame counts as down for this one
  for (int b = 0; b < 3; ++b) {
    io.MouseDown[b] = mouse_down_[b] || mouse_latch_[b];
    mouse_latch_[b] = false;
  }
  for (size_t i = 0; i < key_down_.size(); ++i) {
    io.KeysDown[i] = key_down_[i] || key_latch_[i];
    key_latch_[i] = false;
  }
  ImGui::NewFrame();
}

void UiContext::endFrame() {
  makeCurrent();
  ImGui::Render();
}

bool UiContext::wantsMouse() const {
  makeCurrent();
  return ImGui::GetIO().WantCaptureMouse;
}

bool UiContext::wantsKeyboard() const {
  makeCurrent();
  return ImGui::IsAnyItemActive();
}

}  // namespace ambient::viewer
