// Text placement: line height, em size, anchors and per-character positions as the PNG path
// (ImGui with stb_truetype) has them.
#include <gtest/gtest.h>

#include <cmath>

#include "vector/font_face.h"
#include "vector/text_placement.h"

namespace ambient::vector {
namespace {

viz::Text text(const std::string& s, float size_px, viz::Vec2 anchor) {
  viz::Text t;
  t.text = s;
  t.size_px = size_px;
  t.anchor = anchor;
  return t;
}

TEST(TextPlacement, SizeIsTheLineHeightOfTheFont) {
  // DejaVu Sans: hhea ascent - descent = 1901 + 483 = 2384 units of a 2048 em
  const FontFace& face = embeddedFace();
  EXPECT_EQ(face.ascender - face.descender, 2384);
  EXPECT_NEAR(emForLineHeight(23.84f, face), 20.48, 1e-4);
}

TEST(TextPlacement, AnchorsMoveTheBoxByItsSizeAndFloorItsCorner) {
  const FontFace& face = embeddedFace();
  const double w = advanceWidth("Axis", emForLineHeight(20, face), face);
  const TextPlacement tl = placeText(text("Axis", 20, {0, 0}), {100.6f, 50.7f}, face);
  const TextPlacement c = placeText(text("Axis", 20, {0.5f, 1}), {100.6f, 50.7f}, face);
  ASSERT_EQ(tl.lines.size(), 1u);
  EXPECT_EQ(tl.lines[0].origin.x, 100);  // floored, as ImGui floors the top-left corner
  EXPECT_EQ(c.lines[0].origin.x, std::floor(100.6 - 0.5 * w));
  // the baseline: the same distance below the floored top in both
  EXPECT_NEAR(tl.lines[0].origin.y - 50, c.lines[0].origin.y - std::floor(50.7 - 20), 1e-4);
  // below the top by about the ascent (1901 / 2384 of the line), not more than a pixel off
  EXPECT_NEAR(tl.lines[0].origin.y - 50, 20 * 1901.0 / 2384, 1.0);
}

TEST(TextPlacement, EveryCharacterHasItsStartAlongTheAdvances) {
  const FontFace& face = embeddedFace();
  const float em = emForLineHeight(20, face);
  const std::vector<float> xs = characterStarts("ξ_ω x", em, face);
  ASSERT_EQ(xs.size(), 5u);  // code points, not bytes (ξ and ω take two each)
  EXPECT_EQ(xs[0], 0);
  for (size_t i = 1; i < xs.size(); ++i) EXPECT_GT(xs[i], xs[i - 1]);
  EXPECT_NEAR(xs[4] + advanceWidth("x", em, face), advanceWidth("ξ_ω x", em, face), 1e-3);
}

TEST(TextPlacement, LinesStackBySizeAndEmptyTextPlacesNothing) {
  const FontFace& face = embeddedFace();
  const TextPlacement two = placeText(text("a\nb", 18, {0, 0}), {0, 0}, face);
  ASSERT_EQ(two.lines.size(), 2u);
  EXPECT_NEAR(two.lines[1].origin.y - two.lines[0].origin.y, 18, 1e-4);
  EXPECT_TRUE(placeText(text("", 18, {0, 0}), {0, 0}, face).lines.empty());
  EXPECT_TRUE(placeText(text("a", 0, {0, 0}), {0, 0}, face).lines.empty());
}

}  // namespace
}  // namespace ambient::vector
