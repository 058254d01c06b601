// "did you mean" suggestions for near-miss keys (edit distance, case-insensitive).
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
  // accept at most one edit per three characters (and always one), prefer the closest
  const std::string k = lower(key);
  std::string best;
  int best_distance = 1 + std::max<int>(1, static_cast<int>(key.size()) / 3);
  for (const std::string& c : candidates) {
    const int dist = lower(c) == k ? 0 : editDistance(k, lower(c));
    if (dist < best_distance) {
      best_distance = dist;
      best = c;
    }
  }
  return best;
}

}  // namespace ambient::scene
