#pragma once
/** @file A table of named numeric columns written as CSV (header line, then rows, `%.9g` numbers). */
#include <string>
#include <vector>

namespace bioloco {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}
  /** Adds a row; throws std::invalid_argument if its size differs from the column count. */
  void addRow(const std::vector<double>& values);
  std::size_t rows() const { return data_.size() / columns_.size(); }
  const std::vector<std::string>& columns() const { return columns_; }
  double at(std::size_t row, std::size_t column) const { return data_[row * columns_.size() + column]; }
  /** CSV text; `significant_digits` for numbers. */
  std::string toString(int significant_digits = 9) const;
  /** Writes atomically (see AtomicFile.h). */
  void write(const std::string& path, int significant_digits = 9) const;
  /** Parses CSV text with a header line of names and numeric cells; throws InputError naming line and column. */
  static CsvTable parse(const std::string& text, const std::string& source_name);
  static CsvTable read(const std::string& path);
  /** Index of a column; throws InputError listing the columns if absent. */
  std::size_t column(const std::string& name) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
  std::string source_;
};

}  // namespace bioloco
