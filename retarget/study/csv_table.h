// A CSV file held as strings, with the row filters and grouping that `jodtune fit` and
// `jodtune stats` share. Statistics tools take columns of numbers; this is where text becomes
// numbers, so every error names the file, the row and the column.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace jt::retarget {

class CsvTable {
 public:
  // Reads a comma-separated file whose first non-blank line is the header. Double-quoted fields
  // (with "" escapes) are accepted, with blanks around the quotes ignored and anything else after the
  // closing quote an error; a row with a different number of fields than the header is an error.
  static CsvTable read(const std::filesystem::path& path);
  // Parses CSV text; `name` is used in error messages.
  static CsvTable parse(const std::string& text, const std::string& name);

  const std::string& name() const { return name_; }
  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return lines_.size(); }
  // 1-based line of the file where the header / a data row starts, for messages.
  std::size_t header_line() const { return header_line_; }
  std::size_t line(std::size_t row) const { return lines_[row]; }
  // Index of a column; throws std::runtime_error naming the file and the missing column.
  std::size_t column(const std::string& name) const;
  bool has_column(const std::string& name) const;
  const std::string& cell(std::size_t row, std::size_t col) const {
    return cells_[row * header_.size() + col];
  }
  // The cell as a number (strtod syntax, so "NaN" is accepted); throws naming file, line, column.
  double number(std::size_t row, std::size_t col) const;
  // One numeric column over the given rows.
  std::vector<double> numbers(const std::vector<std::size_t>& rows, std::size_t col) const;

 private:
  std::string name_;
  std::vector<std::string> header_;
  std::vector<std::string> cells_;  // row-major, rows() x header().size()
  std::size_t header_line_ = 1;
  std::vector<std::size_t> lines_;  // per data row
};

// `COL=V1,V2` keeps rows whose COL is one of the values; `COL!=V1,V2` drops them.
struct RowFilter {
  std::string column;
  std::vector<std::string> values;
  bool exclude = false;
  // Parses the command-line spelling; throws std::invalid_argument on a malformed spec.
  static RowFilter parse(const std::string& spec);
  bool keeps(const std::string& value) const;
};

// Rows that pass every filter (AND), in file order.
std::vector<std::size_t> select_rows(const CsvTable& table, const std::vector<RowFilter>& filters);
// Rows among `rows` that pass every filter.
std::vector<std::size_t> select_rows(const CsvTable& table, const std::vector<std::size_t>& rows,
                                     const std::vector<RowFilter>& filters);

struct RowGroup {
  std::vector<std::pair<std::string, std::string>> key;  // (column, value) per --by column
  std::vector<std::size_t> rows;
};

// Splits `rows` by the values of the `by` columns, groups in order of first appearance. With no
// `by` column there is one group holding every row.
std::vector<RowGroup> group_rows(const CsvTable& table, const std::vector<std::size_t>& rows,
                                 const std::vector<std::string>& by);

}  // namespace jt::retarget
