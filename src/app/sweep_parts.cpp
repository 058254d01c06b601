// Shards of a sweep and their part files (sweep_parts.h).
#include "app/sweep_parts.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "app/errors.h"

namespace ambient::app {
namespace {

constexpr const char* kPartPrefix = "# ambient sweep part: ";

// a whole non-negative number, or nullopt
std::optional<long> wholeNumber(const std::string& s) {
  if (s.empty() || s.size() > 9) return std::nullopt;
  for (char c : s)
    if (c < '0' || c > '9') return std::nullopt;
  return std::stol(s);
}

// "point,rest of the row" -> point, rest; nullopt for anything else
std::optional<std::pair<int, std::string>> splitRow(const std::string& line) {
  const size_t comma = line.find(',');
  if (comma == std::string::npos) return std::nullopt;
  const auto point = wholeNumber(line.substr(0, comma));
  if (!point) return std::nullopt;
  return std::make_pair(static_cast<int>(*point), line.substr(comma + 1));
}

}  // namespace

std::vector<int> Shard::points(int total) const {
  std::vector<int> mine;
  for (int i = index - 1; i < total; i += count) mine.push_back(i);
  return mine;
}

Shard parseShard(const std::string& text) {
  const size_t slash = text.find('/');
  const auto k = wholeNumber(text.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : wholeNumber(text.substr(slash + 1));
  if (!k || !n || *n < 1 || *k < 1 || *k > *n)
    throw UsageError("--shard " + text + ": expected K/N with 1 <= K <= N, e.g. --shard 3/8 (the third of eight parts)");
  return {static_cast<int>(*k), static_cast<int>(*n)};
}

std::optional<Shard> shardFromSlurm() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id == nullptr || count == nullptr) return std::nullopt;
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  const auto i = wholeNumber(id), n = wholeNumber(count), m = wholeNumber(min ? min : "0");
  if (!i || !n || !m || *i < *m || *i - *m >= *n || *n < 1)
    throw UsageError(std::string("SLURM_ARRAY_TASK_ID=") + id + ", SLURM_ARRAY_TASK_MIN=" + (min ? min : "") +
                     ", SLURM_ARRAY_TASK_COUNT=" + count +
                     " do not name one task of a contiguous array (submit with --array=0-(N-1), or give --shard K/N)");
  return Shard{static_cast<int>(*i - *m + 1), static_cast<int>(*n)};
}

std::string sceneHash(const std::string& scene_path, const std::vector<std::string>& sets) {
  std::ifstream in(scene_path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  for (const std::string& s : sets) bytes += '\0' + s;
  uint64_t h = 1469598103934665603ull;  // FNV-1a 64: identity of the inputs, not security
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string partLine(const std::string& hash, int points, const Shard& shard) {
  return std::string(kPartPrefix) + "scene " + hash + " points " + std::to_string(points) + " shard " +
         std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

Part readPart(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError("merge: cannot read '" + path + "'");
  Part part;
  part.path = path;
  std::string line;
  // the origin line
  std::getline(in, line);
  std::istringstream origin(line.rfind(kPartPrefix, 0) == 0 ? line.substr(std::string(kPartPrefix).size()) : "");
  std::string w_scene, w_points, w_shard, shard;
  origin >> w_scene >> part.hash >> w_points >> part.points >> w_shard >> shard;
  if (w_scene != "scene" || w_points != "points" || w_shard != "shard" || part.hash.size() != 16 || part.points < 1)
    throw UsageError("merge: " + path + ":1: not a part of `ambient sweep --shard` (it starts with '" +
                     line.substr(0, 60) + "')");
  part.shard = parseShard(shard);
  // the header, then one row per point
  if (!std::getline(in, line) || line.rfind("point,", 0) != 0)
    throw UsageError("merge: " + path + ":2: expected the header 'point,...'");
  std::istringstream header(line.substr(6));
  for (std::string cell; std::getline(header, cell, ',');) part.header.push_back(cell);
  for (int n = 3; std::getline(in, line); ++n) {
    const auto row = splitRow(line);
    if (!row || row->first >= part.points)
      throw UsageError("merge: " + path + ":" + std::to_string(n) + ": not a row of a sweep of " +
                       std::to_string(part.points) + " points");
    part.rows.push_back(*row);
  }
  return part;
}

std::vector<std::pair<int, std::string>> readJournal(const std::string& path, const std::string& line, size_t cells) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  std::vector<std::pair<int, std::string>> done;
  if (text.rfind(line + "\n", 0) != 0) return done;  // another scene, sweep or shard: start afresh
  size_t at = line.size() + 1;
  for (size_t end; (end = text.find('\n', at)) != std::string::npos; at = end + 1) {
    const auto row = splitRow(text.substr(at, end - at));
    if (row && static_cast<size_t>(std::count(row->second.begin(), row->second.end(), ',')) + 1 == cells)
      done.push_back(*row);
  }
  return done;
}

}  // namespace ambient::app
