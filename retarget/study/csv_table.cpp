#include "retarget/study/csv_table.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace jt::retarget {

namespace {

// Splits one record starting at `pos`; advances `pos` past its line end. Quoted fields may hold
// commas and newlines, which is why this is not a getline loop.
bool next_record(const std::string& text, std::size_t& pos, std::vector<std::string>& fields,
                 std::size_t& line, const std::string& name) {
  fields.clear();
  if (pos >= text.size()) return false;
  std::string field;
  bool quoted = false, was_quoted = false;
  const std::size_t start_line = line;
  auto blank = [](const std::string& f) { return f.find_first_not_of(" \t") == std::string::npos; };
  while (pos < text.size()) {
    const char c = text[pos++];
    if (quoted) {
      if (c == '"') {
        if (pos < text.size() && text[pos] == '"') {
          field.push_back('"');
          ++pos;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field.push_back(c);
      }
      continue;
    }
    if (c == '"' && blank(field) && !was_quoted) {
      field.clear();  // blanks before the opening quote are not part of the field
      quoted = was_quoted = true;
    } else if (was_quoted && c != ',' && c != '\n' && c != '\r' && c != ' ' && c != '\t') {
      throw std::runtime_error(name + ": line " + std::to_string(line) + ": text after a quoted field");
    } else if (was_quoted && (c == ' ' || c == '\t')) {
      // blanks after the closing quote are not part of the field either
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
      was_quoted = false;
    } else if (c == '\n') {
      ++line;
      break;
    } else if (c != '\r') {
      field.push_back(c);
    }
  }
  if (quoted)
    throw std::runtime_error(name + ": line " + std::to_string(start_line) + ": unterminated quoted field");
  fields.push_back(std::move(field));
  return true;
}

bool blank_record(const std::vector<std::string>& fields) { return fields.size() == 1 && fields[0].empty(); }

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path.string() + ": read error");
  return parse(ss.str(), path.string());
}

CsvTable CsvTable::parse(const std::string& text, const std::string& name) {
  CsvTable table;
  table.name_ = name;
  std::size_t pos = 0, line = 1;
  std::vector<std::string> fields;
  // UTF-8 byte-order mark written by spreadsheet programs.
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) pos = 3;
  std::size_t header_line = line;
  while (next_record(text, pos, fields, line, name) && blank_record(fields)) header_line = line;
  if (fields.empty() || blank_record(fields)) throw std::runtime_error(name + ": empty CSV file (no header)");
  table.header_ = fields;
  table.header_line_ = header_line;
  const std::size_t width = table.header_.size();
  std::size_t record_line = line;
  while (next_record(text, pos, fields, line, name)) {
    if (!blank_record(fields)) {
      if (fields.size() != width)
        throw std::runtime_error(name + ": line " + std::to_string(record_line) + ": " +
                                 std::to_string(fields.size()) + " fields, the header has " +
                                 std::to_string(width));
      for (auto& f : fields) table.cells_.push_back(std::move(f));
      table.lines_.push_back(record_line);
    }
    record_line = line;
  }
  return table;
}

bool CsvTable::has_column(const std::string& name) const {
  for (const auto& h : header_)
    if (h == name) return true;
  return false;
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return i;
  std::string known;
  for (const auto& h : header_) known += (known.empty() ? "" : ",") + h;
  throw std::runtime_error(name_ + ": no column '" + name + "' (columns: " + known + ")");
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& s = cell(row, col);
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  while (end && (*end == ' ' || *end == '\t')) ++end;
  if (s.empty() || end == begin || *end != '\0')
    throw std::runtime_error(name_ + ": data row " + std::to_string(row + 1) + ", column '" + header_[col] +
                             "': '" + s.substr(0, 40) + "' is not a number");
  return v;
}

std::vector<double> CsvTable::numbers(const std::vector<std::size_t>& rows, std::size_t col) const {
  std::vector<double> out;
  out.reserve(rows.size());
  for (std::size_t r : rows) out.push_back(number(r, col));
  return out;
}

RowFilter RowFilter::parse(const std::string& spec) {
  RowFilter f;
  std::size_t eq = spec.find("!=");
  std::size_t value_start;
  if (eq != std::string::npos) {
    f.exclude = true;
    value_start = eq + 2;
  } else {
    eq = spec.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument("filter '" + spec + "' is not COL=V1,V2 or COL!=V1,V2");
    value_start = eq + 1;
  }
  f.column = spec.substr(0, eq);
  if (f.column.empty()) throw std::invalid_argument("filter '" + spec + "' has no column name");
  std::string rest = spec.substr(value_start);
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = rest.find(',', start);
    f.values.push_back(rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return f;
}

bool RowFilter::keeps(const std::string& value) const {
  bool listed = false;
  for (const auto& v : values) listed = listed || v == value;
  return listed != exclude;
}

std::vector<std::size_t> select_rows(const CsvTable& table, const std::vector<std::size_t>& rows,
                                     const std::vector<RowFilter>& filters) {
  std::vector<std::size_t> cols;
  for (const auto& f : filters) cols.push_back(table.column(f.column));
  std::vector<std::size_t> out;
  for (std::size_t r : rows) {
    bool keep = true;
    for (std::size_t i = 0; i < filters.size() && keep; ++i) keep = filters[i].keeps(table.cell(r, cols[i]));
    if (keep) out.push_back(r);
  }
  return out;
}

std::vector<std::size_t> select_rows(const CsvTable& table, const std::vector<RowFilter>& filters) {
  std::vector<std::size_t> all(table.rows());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return select_rows(table, all, filters);
}

std::vector<RowGroup> group_rows(const CsvTable& table, const std::vector<std::size_t>& rows,
                                 const std::vector<std::string>& by) {
  std::vector<std::size_t> cols;
  for (const auto& b : by) cols.push_back(table.column(b));
  std::vector<RowGroup> groups;
  std::unordered_map<std::string, std::size_t> index;
  std::string key;
  for (std::size_t r : rows) {
    key.clear();
    // ASCII unit separator between values: text data does not contain it, so keys stay distinct.
    for (std::size_t c : cols) key += table.cell(r, c) + '\x1f';
    auto [it, fresh] = index.emplace(key, groups.size());
    if (fresh) {
      RowGroup g;
      for (std::size_t i = 0; i < cols.size(); ++i) g.key.emplace_back(by[i], table.cell(r, cols[i]));
      groups.push_back(std::move(g));
    }
    groups[it->second].rows.push_back(r);
  }
  return groups;
}

}  // namespace jt::retarget
