#pragma once
// CSV files written through a temporary name and renamed when complete, so an interrupted or
// failed run never leaves a truncated table under the final name.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "image/atomic_file.h"

namespace ambient::study {

class CsvWriter {
 public:
  // Opens a temporary file beside `path` and writes the header row; path "-" is standard
  // output, written directly. Throws OutputError if the directory is not writable.
  // `preamble`: lines written before the header (each ending in a newline), e.g. a comment
  CsvWriter(const std::string& path, const std::vector<std::string>& header, const std::string& preamble = "");
  ~CsvWriter();
  void row(const std::vector<double>& values);   // %.10g each
  void rowText(const std::vector<std::string>& cells);
  void commit();                                 // flush, close, rename into place
  // rows and commit throw OutputError naming the path when a write fails (a full disk)

 private:
  [[noreturn]] void fail();  // closes the file, throws OutputError with errno's reason

  std::unique_ptr<image::TempFile> temp_;  // null for standard output
  std::FILE* file_ = nullptr;
  size_t columns_;
};

std::string formatNumber(double x);

}  // namespace ambient::study
