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

  /** Where the table came from: the file or source name given to parse()/read() ("" for a table built in code). */
  const std::string& source() const { return source_; }
  /** Line of `row` in the parsed text (1-based; the header is line 1, blank lines count); for a table built in
   *  code, row + 2 as if it had been written by toString(). */
  std::size_t lineOf(std::size_t row) const { return row < lines_.size() ? lines_[row] : row + 2; }
  /** "SOURCE:LINE: column 'NAME'" (or "row R: column 'NAME'" without a source): where a cell is, for messages. */
  std::string where(std::size_t row, std::size_t column) const;
  /** Throws InputError "SOURCE:LINE: column 'NAME': non-finite value nan (row R of the data)" for the first NaN
   *  or ±inf cell (row by row); returns when every cell is finite. Readers of results call it so that no NaN is
   *  exported or scored. */
  void requireFinite() const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
  std::vector<std::size_t> lines_;  // line of each parsed row in the source text
  std::string source_;
};

}  // namespace bioloco
