// "did you mean" suggestions for near-miss keys (edit distance or a long form, case-insensitive).
#include <algorithm>
#include <cctype>
#include <vector>

#include "scene/scene_error.h"

namespace ambient::scene {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Levenshtein distance with transpositions counted as one edit
int editDistance(const std::string& a, const std::string& b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i) {
    for (size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

}  // namespace

std::string suggestKey(const std::string& key, const std::vector<std::string>& candidates) {
  // the closest candidate within one edit per three characters of the longer name (at least
  // one, but never all of it), so "beany" finds "beanie"; ties go to the earlier candidate
  const std::string k = lower(key);
  std::string best;
  int best_distance = 1 << 30;
  for (const std::string& c : candidates) {
    const std::string lc = lower(c);
    const int longer = static_cast<int>(std::max(k.size(), lc.size()));
    const int dist = lc == k ? 0 : editDistance(k, lc);
    if (dist <= std::max(1, longer / 3) && dist < longer && dist < best_distance) {
      best_distance = dist;
      best = c;
    }
  }
  if (!best.empty()) return best;

  // else a short key that extends a candidate is probably its long form ("mas", "mass" -> "m")
  for (const std::string& c : candidates) {
    const std::string lc = lower(c);
    if (!lc.empty() && k.size() > lc.size() && k.size() <= lc.size() + 3 &&
        k.compare(0, lc.size(), lc) == 0 && lc.size() > best.size())
      best = c;
  }
  return best;
}

}  // namespace ambient::scene
