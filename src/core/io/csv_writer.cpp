#include "vbi_monitor/core/io/csv_writer.h"

#include <cstdio>
#include <stdexcept>

namespace vbi {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), out_(path), columns_(columns.size()) {
  if (!out_) throw std::runtime_error(path + ": cannot open for writing");
  for (size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
  out_ << '\n';
}

void CsvWriter::write(const std::vector<double>& row) {
  if (row.size() != columns_) throw std::logic_error("CsvWriter: row size differs from header");
  for (size_t i = 0; i < row.size(); ++i) {
    std::snprintf(buffer_, sizeof(buffer_), "%.17g", row[i]);
    if (i) out_.put(',');
    out_ << buffer_;
  }
  out_.put('\n');
}

void CsvWriter::close() {
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": write failed (disk full?)");
  out_.close();
}

}  // namespace vbi
