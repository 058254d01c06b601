// `ambient compare A.png B.png [--diff D.png]`: the golden-test comparison for users.
#include <cstdio>

#include "app/commands.h"
#include "app/errors.h"
#include "image/compare.h"
#include "image/png.h"

namespace ambient::app {

int runCompare(const CompareArgs& args) {
  const image::Image expected = image::readPng(args.expected);
  const image::Image actual = image::readPng(args.actual);
  image::CompareOptions opts;
  opts.max_abs = args.max_abs;
  opts.max_fraction = args.max_fraction;
  const image::CompareResult r = image::compareImages(expected, actual, opts);
  std::printf("%s\n", image::describe(r).c_str());
  if (!args.diff.empty() && r.same_size)
    image::writePng(image::diffImage(expected, actual, args.max_abs), args.diff, image::PngLevel::Fast);
  return r.pass ? kOk : kMismatch;
}

}  // namespace ambient::app
