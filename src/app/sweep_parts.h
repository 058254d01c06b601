#pragma once
// Sweeps split into shards (`ambient sweep --shard K/N`, or a Slurm array task's share) and
// merged again (`ambient merge`), with a result byte-identical to a sweep on one machine.
//
// A part is the sweep's CSV with one more column first, `point` (the 0-based index of the
// point in the sweep), and one comment line before the header that says where it comes from:
//     # ambient sweep part: scene 1f0c…e2 points 71 shard 2/8
// (the scene's content hash: the file's bytes and the --set options, so parts of another scene,
// other overrides or another sweep are refused). Every cell is written exactly as `ambient
// sweep` writes it, so the merge copies text and never re-formats a number.
#include <optional>
#include <string>
#include <vector>

namespace ambient::app {

struct Shard {
  int index = 1, count = 1;  // this is part `index` of `count` (1-based)
  // the points of `points` this shard runs: i with i mod count == index - 1 (strided, so slow
  // and fast regions of a parameter spread over every shard)
  std::vector<int> points(int total) const;
};

// "K/N" (1 <= K <= N); throws UsageError naming the option
Shard parseShard(const std::string& text);
// the share of a Slurm array task (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1 of
// SLURM_ARRAY_TASK_COUNT), when those are set; throws UsageError when they are inconsistent
std::optional<Shard> shardFromSlurm();

// a 16-hex-digit FNV-1a 64 hash of the scene file's bytes and the --set options, in order
std::string sceneHash(const std::string& scene_path, const std::vector<std::string>& sets);

// the comment line of a part
std::string partLine(const std::string& hash, int points, const Shard& shard);

// One part as read back: its origin, its header (without `point`) and its rows' cells.
struct Part {
  std::string path;
  std::string hash;
  int points = 0;
  Shard shard;
  std::vector<std::string> header;  // the sweep's columns
  std::vector<std::pair<int, std::string>> rows;  // point, the row's text without its point cell
};
// Reads a part; throws UsageError naming the file and line for anything that is not one.
Part readPart(const std::string& path);

// The completed points of an interrupted shard's journal (`PART.resume`): point -> row text
// (the `cells` cells after `point`), when its first line is `line`; empty otherwise. A last
// line without its newline (the task was killed while writing it) is left out, to be redone.
std::vector<std::pair<int, std::string>> readJournal(const std::string& path, const std::string& line, size_t cells);

}  // namespace ambient::app
