#pragma once
// What `ambient snapshot check` found for one case, as its console line, the HTML report and
// the JUnit XML see it.
#include <cstdint>
#include <string>
#include <vector>

#include "app/snapshot_manifest.h"
#include "image/compare.h"

namespace ambient::app {

enum class SnapshotStatus {
  Pass,     // within the case's tolerance
  Fail,     // rendered, but beyond the tolerance (or another size)
  Missing,  // rendered, no golden to compare with
  Error,    // the render itself failed (bad scene or override, crash)
};

struct SnapshotOutcome {
  SnapshotCase c;
  SnapshotStatus status = SnapshotStatus::Error;
  image::CompareResult compare;    // Pass and Fail only
  std::string message;             // the console line after the name
  std::string golden;              // the golden's path (may not exist)
  std::string actual, diff;        // files written for a failure, "" if none
  std::vector<uint8_t> expected_png, actual_png, diff_png;  // PNG bytes for the report, may be empty
  double seconds = 0;              // wall time of the render, s
};

// "pass", "FAIL", "MISSING", "ERROR"
inline const char* statusWord(SnapshotStatus s) {
  switch (s) {
    case SnapshotStatus::Pass: return "pass";
    case SnapshotStatus::Fail: return "FAIL";
    case SnapshotStatus::Missing: return "MISSING";
    case SnapshotStatus::Error: return "ERROR";
  }
  return "?";
}

}  // namespace ambient::app
