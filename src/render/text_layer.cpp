// Text and overlay through Dear ImGui (see example_null for ImGui without a window).
#include "render/text_layer.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "font/embedded_font.h"
#include "render/current_imgui.h"
#include "render/renderer.h"

namespace ambient::render {
namespace {

// loaded sizes (px); a text is drawn with the nearest larger one, scaled down
constexpr const auto& kFontSizes = font::kLoadedSizes;

// Latin-1, Greek, punctuation (dashes, primes), arrows, the common math operators
constexpr ImWchar kGlyphRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x2044,
                                    0x2190, 0x21FF, 0x2200, 0x22FF, 0};

ImU32 toImColor(const viz::Color& c) {
  auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  return IM_COL32(byte(c.r), byte(c.g), byte(c.b), byte(c.a));
}

// Moves the draw data of a frame that fills `vp` of a larger framebuffer: the backend maps
// DisplayPos..DisplayPos + DisplaySize onto the whole framebuffer, so a display that starts
// the viewport's offset before the frame's origin puts frame pixel (0, 0) at the viewport's
// top-left. Every clip rectangle is held to the frame first (text pushes a huge one), so
// nothing lands outside the viewport. Over a whole framebuffer nothing moves.
void placeDrawData(ImDrawData* data, const TextLayer::Placement& where) {
  const Viewport& vp = where.viewport;
  const float w = static_cast<float>(vp.width), h = static_cast<float>(vp.height);
  for (int i = 0; i < data->CmdListsCount; ++i)
    for (ImDrawCmd& cmd : data->CmdLists[i]->CmdBuffer) {
      ImVec4& r = cmd.ClipRect;
      r = ImVec4(std::clamp(r.x, 0.0f, w), std::clamp(r.y, 0.0f, h), std::clamp(r.z, 0.0f, w),
                 std::clamp(r.w, 0.0f, h));
    }
  const int top = where.target_height - vp.y - vp.height;  // viewport rows above the frame
  data->DisplayPos = ImVec2(-static_cast<float>(vp.x), -static_cast<float>(top));
  data->DisplaySize = ImVec2(static_cast<float>(where.target_width), static_cast<float>(where.target_height));
}

}  // namespace

TextLayer::TextLayer() {
  IMGUI_CHECKVERSION();
  // CreateContext makes the new context current when none is: the caller's (or none) is
  // restored at the end either way
  CurrentImGui current(ImGui::GetCurrentContext());
  ctx_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(ctx_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;

  // fonts are added on first use (load): the whole ladder of sizes made a 4-megapixel atlas
  // whose rasterization and upload cost a still about 0.1 s
  fonts_.assign(std::size(kFontSizes), nullptr);

  // style: the default dark theme, focus-independent title bar (determinism)
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 4;
  style.Colors[ImGuiCol_TitleBgActive] = style.Colors[ImGuiCol_TitleBg];
  style.Colors[ImGuiCol_TitleBgCollapsed] = style.Colors[ImGuiCol_TitleBg];

  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext(ctx_);  // makes no context current: `current` restores the caller's
    throw RenderError("render: ImGui OpenGL 3 backend failed to initialise");
  }
}

TextLayer::~TextLayer() {
  {
    CurrentImGui current(ctx_);
    ImGui_ImplOpenGL3_Shutdown();
  }
  // DestroyContext leaves the current context alone unless it is the one destroyed
  ImGui::DestroyContext(ctx_);
}

namespace {
// the smallest loaded size not below `size_px` (the largest for anything bigger)
size_t sizeIndex(float size_px) {
  for (size_t i = 0; i < std::size(kFontSizes); ++i)
    if (kFontSizes[i] >= size_px - 0.01f) return i;
  return std::size(kFontSizes) - 1;
}
}  // namespace

void TextLayer::load(float size_px) {
  // DejaVu Sans from the binary (the same glyphs on every machine), rasterized at the pixel
  // size without oversampling: 3x2 oversampling cost ~0.45 s per process
  const size_t i = sizeIndex(size_px);
  if (fonts_[i]) return;
  ImGuiIO& io = ImGui::GetIO();
  ImFontConfig cfg;
  cfg.OversampleH = 1;
  cfg.OversampleV = 1;
  cfg.FontDataOwnedByAtlas = false;  // the bytes live in the binary
  ImFont* font = io.Fonts->AddFontFromMemoryTTF(const_cast<unsigned char*>(font::embeddedFontData()),
                                                font::embeddedFontSize(), kFontSizes[i], &cfg, kGlyphRanges);
  if (!font) {
    cfg.SizePixels = kFontSizes[i];
    font = io.Fonts->AddFontDefault(&cfg);
  }
  fonts_[i] = font;
  atlas_stale_ = true;
}

void TextLayer::prepareFonts(const std::vector<PlacedText>& texts, const viz::Overlay& overlay) {
  // the sizes this frame uses (ImGui needs one font even for an empty frame)
  if (overlay.visible) load(overlay.font_px);
  for (const PlacedText& t : texts)
    if (!t.text->text.empty() && t.text->size_px > 0) load(t.text->size_px);
  if (std::none_of(fonts_.begin(), fonts_.end(), [](ImFont* f) { return f != nullptr; }))
    load(kFontSizes[1]);
  if (!atlas_stale_) return;

  // a new size: rebuild the atlas and replace the backend's texture
  ImGuiIO& io = ImGui::GetIO();
  if (!io.Fonts->Build()) throw RenderError("render: ImGui font atlas failed to build");
  io.FontDefault = *std::find_if(fonts_.begin(), fonts_.end(), [](ImFont* f) { return f != nullptr; });
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  if (!ImGui_ImplOpenGL3_CreateFontsTexture())
    throw RenderError("render: ImGui font texture failed to upload");
  atlas_stale_ = false;
}

ImFont* TextLayer::pick(float size_px) const { return fonts_[sizeIndex(size_px)]; }

void TextLayer::draw(const std::vector<PlacedText>& texts, const viz::Overlay& overlay,
                     const Placement& where) {
  CurrentImGui current(ctx_);
  width_ = where.viewport.width;
  height_ = where.viewport.height;
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
  io.DeltaTime = 1.0f / 30.0f;

  prepareFonts(texts, overlay);

  // the overlay's font scale is global to the frame (the title bar uses it too)
  if (overlay.visible) io.FontGlobalScale = overlay.font_px / pick(overlay.font_px)->FontSize;

  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  for (const PlacedText& t : texts) addText(t);
  if (overlay.visible) addOverlay(overlay);
  ImGui::Render();
  placeDrawData(ImGui::GetDrawData(), where);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void TextLayer::addText(const PlacedText& placed) {
  const viz::Text& t = *placed.text;
  if (t.text.empty() || t.size_px <= 0) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  ImFont* font = pick(t.size_px);
  const char* begin = t.text.c_str();
  const char* end = begin + t.text.size();

  // anchor within the unrotated box; a huge clip rect so glyphs that only land on screen
  // after rotation are not culled
  const ImVec2 box = font->CalcTextSizeA(t.size_px, FLT_MAX, 0, begin, end);
  const ImVec2 p(placed.pos.x, placed.pos.y);
  const ImVec2 top_left(p.x - t.anchor.x * box.x, p.y - t.anchor.y * box.y);
  dl->PushClipRect(ImVec2(-1e5f, -1e5f), ImVec2(1e5f, 1e5f));
  const int v0 = dl->VtxBuffer.Size;
  dl->AddText(font, t.size_px, top_left, toImColor(t.color), begin, end);
  dl->PopClipRect();

  // vertical: rotate the new vertices 90 deg counter-clockwise (on screen) about the anchor
  if (t.vertical) {
    for (int i = v0; i < dl->VtxBuffer.Size; ++i) {
      ImVec2& v = dl->VtxBuffer[i].pos;
      const float dx = v.x - p.x, dy = v.y - p.y;
      v = ImVec2(p.x + dy, p.y - dx);
    }
  }
}

void TextLayer::addOverlay(const viz::Overlay& overlay) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float px = overlay.font_px;
  ImFont* font = pick(px);
  const bool titled = !overlay.title.empty();

  // explicit size from the text (auto-resize would lag one frame behind the content)
  float text_w = 0;
  for (const std::string& line : overlay.lines)
    text_w = std::max(text_w, font->CalcTextSizeA(px, FLT_MAX, 0, line.c_str()).x);
  if (titled)
    text_w = std::max(text_w, font->CalcTextSizeA(px, FLT_MAX, 0, overlay.title.c_str()).x +
                                  2 * style.FramePadding.x - 2 * style.WindowPadding.x);
  const float n = static_cast<float>(overlay.lines.size());
  const float title_h = titled ? px + 2 * style.FramePadding.y : 0;
  const float body_h = n > 0 ? n * px + (n - 1) * style.ItemSpacing.y : 0;
  const ImVec2 size(std::ceil(text_w + 2 * style.WindowPadding.x + 2),
                    std::ceil(title_h + body_h + 2 * style.WindowPadding.y));

  // pinned to the requested corner with a margin
  const float margin = std::round(0.5f * px);
  const ImVec2 pivot(overlay.corner.x > 0.5f ? 1.0f : 0.0f, overlay.corner.y > 0.5f ? 1.0f : 0.0f);
  const ImVec2 pos(pivot.x > 0 ? width_ - margin : margin, pivot.y > 0 ? height_ - margin : margin);
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always, pivot);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.6f);

  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoScrollbar |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoInputs |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                 (titled ? 0 : ImGuiWindowFlags_NoTitleBar);
  ImGui::PushFont(font);
  ImGui::Begin((overlay.title + "###ambient_overlay").c_str(), nullptr, flags);
  for (const std::string& line : overlay.lines) ImGui::TextUnformatted(line.c_str());
  ImGui::End();
  ImGui::PopFont();
}

}  // namespace ambient::render
