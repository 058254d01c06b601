// Tick positions and labels for plot axes (linear 1-2-5 steps, log decades).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "viz/plot.h"

namespace ambient::viz {
namespace {

constexpr const char* kMinus = "\xE2\x88\x92";   // U+2212, the typographic minus

// multiples of `step` inside [lo, hi], computed as k * step (no accumulated error)
std::vector<double> multiples(double lo, double hi, double step) {
  std::vector<double> out;
  const double eps = 1e-9 * (hi - lo);
  const double k0 = std::ceil((lo - eps) / step), k1 = std::floor((hi + eps) / step);
  for (double k = k0; k <= k1; ++k) out.push_back(k == 0 ? 0.0 : k * step);
  return out;
}

// m × 10^k inside [lo, hi] for the mantissas given, ascending
std::vector<double> mantissaTicks(double lo, double hi, const std::vector<int>& mantissas) {
  std::vector<double> out;
  const int e0 = static_cast<int>(std::floor(std::log10(lo))) - 1;
  const int e1 = static_cast<int>(std::ceil(std::log10(hi))) + 1;
  for (int e = e0; e <= e1; ++e)
    for (int m : mantissas) {
      const double v = m * std::pow(10.0, e);
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) out.push_back(v);
    }
  return out;
}

std::string superscript(int e) {
  static const char* kDigits[] = {"\xE2\x81\xB0", "\xC2\xB9", "\xC2\xB2", "\xC2\xB3",
                                  "\xE2\x81\xB4", "\xE2\x81\xB5", "\xE2\x81\xB6", "\xE2\x81\xB7",
                                  "\xE2\x81\xB8", "\xE2\x81\xB9"};
  std::string out = e < 0 ? "\xE2\x81\xBB" : "";   // U+207B superscript minus
  for (char c : std::to_string(std::abs(e))) out += kDigits[c - '0'];
  return out;
}

// "%.*f" without a negative zero, with the Unicode minus
std::string decimal(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v));
  std::string s = buf;
  const bool zero = s.find_first_not_of("0.") == std::string::npos;
  return (v < 0 && !zero) ? kMinus + s : s;
}

// "2.5e-4": the fewest mantissa digits that still separate ticks `step` apart
std::string scientific(double v, double step) {
  if (v == 0) return "0";
  const int e = static_cast<int>(std::floor(std::log10(std::abs(v)) + 1e-9));
  const int step_e = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  int decimals = std::clamp(e - step_e, 0, 6);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) / std::pow(10.0, e));
  std::string m = buf;
  if (m.find('.') != std::string::npos) {
    while (m.back() == '0') m.pop_back();
    if (m.back() == '.') m.pop_back();
  }
  return (v < 0 ? std::string(kMinus) : std::string()) + m + "e" + std::to_string(e);
}

}  // namespace

float plotTextPx(float pt, float px_per_pt) {
  // DejaVu Sans: ascender - descender = 2384 / 2048 em, and the renderer sizes fonts by it
  return pt * px_per_pt * (2384.0f / 2048.0f);
}

std::vector<double> niceTicks(double lo, double hi, bool log, int max_ticks) {
  if (lo > hi) std::swap(lo, hi);
  max_ticks = std::max(max_ticks, 2);
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  if (log) {
    if (lo <= 0 || hi <= lo) return {};
    const int e0 = static_cast<int>(std::ceil(std::log10(lo) - 1e-9));
    const int e1 = static_cast<int>(std::floor(std::log10(hi) + 1e-9));
    // three or more decades: every `stride`-th decade
    if (e1 - e0 >= 2) {
      for (int stride : {1, 2, 3, 5, 10, 20, 50, 100}) {
        std::vector<double> out;
        for (int e = e0; e <= e1; ++e)
          if (e % stride == 0) out.push_back(std::pow(10.0, e));
        if (static_cast<int>(out.size()) <= max_ticks && out.size() >= 2) return out;
      }
    }
    // fewer decades: 1-2-5 or 1..9 mantissas, else linear ticks
    std::vector<double> t = mantissaTicks(lo, hi, {1, 2, 5});
    if (t.size() >= 3 && static_cast<int>(t.size()) <= max_ticks) return t;
    t = mantissaTicks(lo, hi, {1, 2, 3, 4, 5, 6, 7, 8, 9});
    if (t.size() >= 3 && static_cast<int>(t.size()) <= max_ticks) return t;
    return niceTicks(lo, hi, false, max_ticks);
  }
  if (hi == lo) return {lo};
  // the smallest 1/2/5 step giving at most max_ticks ticks
  const double span = hi - lo;
  double decade = std::pow(10.0, std::floor(std::log10(span / max_ticks)));
  for (int guard = 0; guard < 8; ++guard, decade *= 10)
    for (double m : {1.0, 2.0, 5.0}) {
      std::vector<double> out = multiples(lo, hi, m * decade);
      if (static_cast<int>(out.size()) <= max_ticks) return out;
    }
  return {lo, hi};
}

std::vector<double> minorLogTicks(double lo, double hi) {
  if (lo > hi) std::swap(lo, hi);
  if (!(lo > 0) || !std::isfinite(hi) || std::log10(hi / lo) > 12) return {};
  return mantissaTicks(lo, hi, {2, 3, 4, 5, 6, 7, 8, 9});
}

std::string tickLabel(double value, double step, bool log) {
  if (!std::isfinite(value)) return "";
  if (log && value > 0) {
    const double e = std::log10(value);
    if (std::abs(e - std::round(e)) < 1e-9) return "10" + superscript(static_cast<int>(std::round(e)));
    // a sub-decade tick: as many decimals as its own magnitude needs
    const int decimals = std::max(0, -static_cast<int>(std::floor(e + 1e-9)));
    return decimal(value, decimals);
  }
  step = std::abs(step);
  if (!(step > 0) || !std::isfinite(step)) step = std::abs(value) > 0 ? std::abs(value) : 1;
  if (std::abs(value) < 1e-9 * step) value = 0;
  if (std::abs(value) >= 1e5 || step < 1e-3) return scientific(value, step);
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  return decimal(value, decimals);
}

}  // namespace ambient::viz
