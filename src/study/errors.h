#pragma once
// The errors of runs, animations and figures; front-ends map them onto their own reports
// (the CLI onto exit codes, app/errors.h).
#include <stdexcept>
#include <string>

namespace ambient::study {

// A request that cannot be met as asked (a bad option, column or value).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writing an output file failed part-way (a full disk, an I/O error).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The simulation stopped (non-finite state, vortex inside the body...): says when and why.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ambient::study
