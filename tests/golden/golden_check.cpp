// One golden-image case: run the real CLI on a real scene at a fixed time, compare the PNG
// with tests/golden/<name>.png (f3d-style thresholds), and on failure write <name>.actual.png
// and <name>.diff.png next to the test output with every number on one line.
//
//   golden_check AMBIENT NAME GOLDEN_DIR OUT_DIR MAX_ABS MAX_FRACTION -- render args...
//
// AMBIENT_UPDATE_GOLDEN=1 copies the actual image over the golden instead (then look at it).
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "image/compare.h"
#include "image/png.h"

namespace fs = std::filesystem;
using namespace ambient::image;

namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 8 || std::string(argv[7]) != "--") {
    std::fprintf(stderr, "usage: golden_check AMBIENT NAME GOLDEN_DIR OUT_DIR MAX_ABS MAX_FRACTION -- args\n");
    return 2;
  }
  const std::string ambient = argv[1], name = argv[2];
  const fs::path golden = fs::path(argv[3]) / (name + ".png");
  const fs::path out_dir = argv[4];
  CompareOptions opts;
  opts.max_abs = std::atoi(argv[5]);
  opts.max_fraction = std::atof(argv[6]);
  fs::create_directories(out_dir);
  const fs::path actual = out_dir / (name + ".actual.png");
  const fs::path diff = out_dir / (name + ".diff.png");

  // render through the CLI exactly as a user would
  std::string cmd = quote(ambient) + " render";
  for (int i = 8; i < argc; ++i) cmd += " " + quote(argv[i]);
  cmd += " -q -o " + quote(actual.string());
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::fprintf(stderr, "%s: render failed (status %d): %s\n", name.c_str(), rc, cmd.c_str());
    return 1;
  }

  if (std::getenv("AMBIENT_UPDATE_GOLDEN")) {
    fs::copy_file(actual, golden, fs::copy_options::overwrite_existing);
    fs::remove(actual);
    std::printf("%s: golden updated: %s (look at it before committing)\n", name.c_str(), golden.c_str());
    return 0;
  }
  if (!fs::exists(golden)) {
    std::fprintf(stderr, "%s: FAIL: no golden %s; actual image written to %s "
                 "(AMBIENT_UPDATE_GOLDEN=1 ctest -L golden creates it)\n",
                 name.c_str(), golden.c_str(), actual.c_str());
    return 1;
  }

  const Image expected = readPng(golden.string());
  const Image got = readPng(actual.string());
  const CompareResult r = compareImages(expected, got, opts);
  std::printf("%s: %s\n", name.c_str(), describe(r).c_str());
  if (r.pass) {
    fs::remove(actual);
    fs::remove(diff);
    return 0;
  }
  if (r.same_size) writePng(diffImage(expected, got, opts.max_abs), diff.string());
  std::fprintf(stderr, "%s: actual %s, diff %s\n", name.c_str(), actual.c_str(), diff.c_str());
  return 1;
}
