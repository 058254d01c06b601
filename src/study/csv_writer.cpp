// CSV output through a temporary file, or straight to standard output for path "-".
#include "study/csv_writer.h"

#include <cerrno>
#include <cstring>

#include "study/errors.h"
#include "study/output_path.h"

namespace ambient::study {

std::string formatNumber(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header, const std::string& preamble)
    : columns_(header.size()) {
  if (path == "-") {
    file_ = stdout;
    std::fputs(preamble.c_str(), file_);
    rowText(header);
    return;
  }
  makeParentDirectories(path);
  temp_ = std::make_unique<image::TempFile>(path);
  file_ = std::fopen(temp_->path().c_str(), "w");
  if (!file_) throw OutputError("cannot write " + path + ": " + std::strerror(errno));
  std::fputs(preamble.c_str(), file_);
  rowText(header);
}

CsvWriter::~CsvWriter() {
  if (file_ && temp_) std::fclose(file_);  // standard output stays open
}

void CsvWriter::rowText(const std::vector<std::string>& cells) {
  for (size_t i = 0; i < cells.size(); ++i) {
    std::fputs(cells[i].c_str(), file_);
    std::fputc(i + 1 < cells.size() ? ',' : '\n', file_);
  }
  // a full disk stops the run at once (the buffered stream fails at its next flush), not after
  // the whole simulation; the temporary file goes with this object
  if (std::ferror(file_)) fail();
}

void CsvWriter::fail() {
  const std::string why = std::strerror(errno);
  if (temp_) std::fclose(file_);
  file_ = nullptr;
  throw OutputError("writing " + (temp_ ? temp_->finalPath() : std::string("standard output")) +
                    " failed: " + why);
}

void CsvWriter::row(const std::vector<double>& values) {
  std::vector<std::string> cells;
  cells.reserve(values.size());
  for (double v : values) cells.push_back(formatNumber(v));
  rowText(cells);
}

void CsvWriter::commit() {
  if (std::fflush(file_) != 0 || std::ferror(file_)) fail();
  if (!temp_) {  // standard output: flushed, nothing to rename
    file_ = nullptr;
    return;
  }
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed) throw OutputError("writing " + temp_->finalPath() + " failed: " + std::strerror(errno));
  temp_->commit();
}

}  // namespace ambient::study
