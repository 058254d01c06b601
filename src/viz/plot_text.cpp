// DejaVu Sans metrics and the sub/superscript markup of plot labels.
#include "viz/plot_text.h"

#include <array>
#include <cstdint>

namespace ambient::viz {
namespace {

// advance widths in 1/1000 of the font height (ascender - descender), read from DejaVuSans.ttf
constexpr std::array<uint16_t, 95> kAscii = {{
    273, 344, 395, 720, 547, 816, 670, 236, 335, 335, 430, 720, 273, 310, 273, 289,
    547, 547, 547, 547, 547, 547, 547, 547, 547, 547, 289, 289, 720, 720, 720, 456,
    859, 588, 589, 600, 661, 543, 494, 666, 646, 253, 253, 563, 479, 741, 643, 676,
    518, 676, 597, 545, 525, 629, 588, 849, 589, 525, 589, 335, 289, 335, 720, 430,
    430, 526, 545, 472, 545, 529, 302, 545, 544, 239, 239, 497, 239, 837, 544, 526,
    545, 545, 353, 448, 337, 544, 508, 703, 508, 508, 451, 547, 289, 547, 720,
}};
constexpr std::array<uint16_t, 96> kLatin1 = {{
    273, 344, 547, 547, 547, 547, 289, 430, 430, 859, 405, 526, 720, 310, 859, 430,
    430, 720, 344, 344, 430, 547, 547, 273, 430, 344, 405, 526, 833, 833, 833, 456,
    588, 588, 588, 588, 588, 588, 837, 600, 543, 543, 543, 543, 253, 253, 253, 253,
    666, 643, 676, 676, 676, 676, 676, 720, 676, 629, 629, 629, 629, 525, 520, 541,
    526, 526, 526, 526, 526, 526, 844, 472, 529, 529, 529, 529, 239, 239, 239, 239,
    526, 544, 526, 526, 526, 526, 526, 720, 526, 544, 544, 544, 544, 508, 545, 508,
}};
constexpr std::array<uint16_t, 144> kGreek = {{
    562, 488, 740, 556, 239, 239, 643, 558, 516, 516, 430, 472, 472, 472, 289, 253,
    516, 516, 516, 516, 430, 430, 595, 273, 641, 748, 351, 516, 698, 516, 708, 709,
    291, 588, 589, 479, 588, 543, 589, 646, 676, 253, 563, 588, 741, 643, 543, 676,
    646, 518, 516, 543, 525, 525, 676, 589, 676, 656, 253, 525, 566, 464, 544, 291,
    497, 566, 548, 508, 526, 464, 467, 544, 526, 291, 506, 508, 547, 480, 479, 526,
    517, 545, 504, 544, 517, 497, 567, 496, 567, 719, 291, 497, 526, 497, 719, 563,
    528, 532, 600, 724, 600, 567, 719, 570, 676, 526, 557, 504, 494, 394, 567, 567,
    743, 539, 802, 719, 651, 566, 680, 528, 590, 521, 659, 537, 601, 526, 525, 461,
    570, 545, 472, 239, 676, 529, 529, 520, 545, 600, 741, 559, 545, 604, 600, 604,
}};

constexpr float kShiftScale = 0.7f;   // size of sub/superscripts relative to the line
constexpr float kAscent = 1901.0f / 2384.0f;   // baseline below the box top, fraction of size

// next code point of a UTF-8 string (invalid bytes are taken as Latin-1)
char32_t nextCodePoint(const std::string& s, size_t& i) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
  if (extra > 0 && i + extra >= s.size()) extra = 0;
  char32_t cp = extra == 0 ? c : extra == 1 ? (c & 0x1F) : extra == 2 ? (c & 0x0F) : (c & 0x07);
  for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (b(i + k) & 0x3F);
  i += 1 + extra;
  return cp;
}

float advance(char32_t cp) {
  if (cp >= 32 && cp < 127) return kAscii[cp - 32] * 1e-3f;
  if (cp >= 160 && cp < 256) return kLatin1[cp - 160] * 1e-3f;
  if (cp >= 0x370 && cp < 0x400) return kGreek[cp - 0x370] * 1e-3f;
  if (cp >= 0x2190 && cp < 0x2300) return 0.72f;   // arrows and math operators
  return 0.6f;
}

// the plain character a Unicode super/subscript stands for ("" if cp is none), and its shift
const char* unshifted(char32_t cp, int& shift) {
  static const char* kDigits[] = {"0", "1", "2", "3", "4", "5", "6", "7", "8", "9"};
  shift = 1;
  if (cp == 0xB9) return "1";
  if (cp == 0xB2) return "2";
  if (cp == 0xB3) return "3";
  if (cp == 0x2070 || (cp >= 0x2074 && cp <= 0x2079)) return kDigits[cp - 0x2070];
  if (cp == 0x207A) return "+";
  if (cp == 0x207B) return "\xE2\x88\x92";
  if (cp == 0x207F) return "n";
  shift = -1;
  if (cp >= 0x2080 && cp <= 0x2089) return kDigits[cp - 0x2080];
  if (cp == 0x208A) return "+";
  if (cp == 0x208B) return "\xE2\x88\x92";
  shift = 0;
  return "";
}

bool wordChar(char32_t cp) {
  return (cp >= '0' && cp <= '9') || (cp >= 'A' && cp <= 'Z') || (cp >= 'a' && cp <= 'z') ||
         (cp >= 0x370 && cp < 0x400);
}

void append(std::vector<TextRun>& runs, const std::string& piece, int shift) {
  if (piece.empty()) return;
  if (runs.empty() || runs.back().shift != shift) runs.push_back({"", shift});
  runs.back().text += piece;
}

// the shifted word after '_' or '^' starting at i: a braced group or letters/digits
std::string shiftedWord(const std::string& text, size_t& i) {
  if (i < text.size() && text[i] == '{') {
    const size_t close = text.find('}', i + 1);
    const size_t end = close == std::string::npos ? text.size() : close;
    std::string word = text.substr(i + 1, end - i - 1);
    i = close == std::string::npos ? end : end + 1;
    return word;
  }
  const size_t start = i;
  while (i < text.size()) {
    size_t j = i;
    if (!wordChar(nextCodePoint(text, j))) break;
    i = j;
  }
  return text.substr(start, i - start);
}

}  // namespace

float textWidth(const std::string& utf8, float size_px) {
  float w = 0;
  for (size_t i = 0; i < utf8.size();) w += advance(nextCodePoint(utf8, i));
  return w * size_px;
}

std::vector<TextRun> parseRichText(const std::string& text) {
  std::vector<TextRun> runs;
  for (size_t i = 0; i < text.size();) {
    const char c = text[i];
    // escapes and markup
    if (c == '\\' && i + 1 < text.size() && (text[i + 1] == '_' || text[i + 1] == '^')) {
      append(runs, std::string(1, text[i + 1]), 0);
      i += 2;
      continue;
    }
    if ((c == '_' || c == '^') && i + 1 < text.size()) {
      size_t j = i + 1;
      const std::string word = shiftedWord(text, j);
      if (!word.empty()) {
        append(runs, word, c == '^' ? 1 : -1);
        i = j;
        continue;
      }
    }
    // unicode super/subscripts, then plain characters
    const size_t start = i;
    int shift = 0;
    const char* plain = unshifted(nextCodePoint(text, i), shift);
    if (shift != 0) append(runs, plain, shift);
    else append(runs, text.substr(start, i - start), 0);
  }
  return runs;
}

float richTextWidth(const std::string& text, float size_px) {
  float w = 0;
  for (const TextRun& r : parseRichText(text))
    w += textWidth(r.text, r.shift == 0 ? size_px : kShiftScale * size_px);
  return w;
}

void addRichText(std::vector<Item>& items, const std::string& text, Vec2 pos, float size_px,
                 Color color, Vec2 anchor, bool vertical) {
  const std::vector<TextRun> runs = parseRichText(text);
  if (runs.empty()) return;
  float total = 0;
  for (const TextRun& r : runs) total += textWidth(r.text, r.shift == 0 ? size_px : kShiftScale * size_px);

  // lay the runs out left to right in the unrotated box, relative to the anchor point
  float dx = -anchor.x * total;
  const float top = -anchor.y * size_px;
  for (const TextRun& r : runs) {
    const float s = r.shift == 0 ? size_px : kShiftScale * size_px;
    // shifted runs: baseline raised by 0.36 or lowered by 0.16 of the line's size
    const float baseline = top + kAscent * size_px - (r.shift > 0 ? 0.36f : r.shift < 0 ? -0.16f : 0) * size_px;
    const float dy = baseline - kAscent * s;
    Text t;
    t.text = r.text;
    t.pos_px = true;
    t.size_px = s;
    t.color = color;
    t.anchor = {0, 0};
    t.vertical = vertical;
    // vertical: the offset turns with the label (90° counter-clockwise on screen)
    t.pos = vertical ? Vec2{pos.x + dy, pos.y - dx} : Vec2{pos.x + dx, pos.y + dy};
    items.push_back(t);
    dx += textWidth(r.text, s);
  }
}

}  // namespace ambient::viz
