// CSV output through a temporary file.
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

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header)
    : temp_((makeParentDirectories(path), path)), columns_(header.size()) {
  file_ = std::fopen(temp_.path().c_str(), "w");
  if (!file_) throw OutputError("cannot write " + path + ": " + std::strerror(errno));
  rowText(header);
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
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
  std::fclose(file_);
  file_ = nullptr;
  throw OutputError("writing " + temp_.finalPath() + " failed: " + why);
}

void CsvWriter::row(const std::vector<double>& values) {
  std::vector<std::string> cells;
  cells.reserve(values.size());
  for (double v : values) cells.push_back(formatNumber(v));
  rowText(cells);
}

void CsvWriter::commit() {
  if (std::fflush(file_) != 0 || std::ferror(file_)) fail();
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed) throw OutputError("writing " + temp_.finalPath() + " failed: " + std::strerror(errno));
  temp_.commit();
}

}  // namespace ambient::study
