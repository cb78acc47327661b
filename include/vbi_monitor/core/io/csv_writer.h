// Writes rows of numbers as CSV with a header row (full double precision, so runs compare exactly).
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace vbi {

class CsvWriter {
 public:
  /// Throws std::runtime_error naming the file if it cannot be opened.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  void write(const std::vector<double>& row);
  /// Throws std::runtime_error if any write failed (disk full, ...): no data is lost silently.
  void close();

 private:
  std::string path_;
  std::ofstream out_;
  size_t columns_;
  char buffer_[32];
};

}  // namespace vbi
