#include "retarget/study/metric_evaluation_csv.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <stdexcept>

#include "retarget/study/csv_table.h"

namespace jt::retarget {
namespace {

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return s.substr(b, e - b);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::size_t find_column(const std::vector<std::string>& header, std::initializer_list<const char*> names) {
  for (std::size_t i = 0; i < header.size(); ++i)
    for (const char* n : names)
      if (lower(header[i]) == n) return i;
  return header.size();
}

std::vector<EvaluationRow> evaluation_rows(const CsvTable& table) {
  const std::string& name = table.name();
  auto fail = [&name](std::size_t line, const std::string& what) {
    throw std::runtime_error(name + ": line " + std::to_string(line) + ": " + what);
  };
  std::vector<std::string> header;
  for (const std::string& h : table.header()) header.push_back(trim(h));
  if (header.size() < 3)
    fail(table.header_line(), "the header has " + std::to_string(header.size()) +
                                  " columns; reference, test and score are needed");
  std::size_t col_ref = 0, col_test = 1, col_score = 2;
  const std::size_t r = find_column(header, {"reference", "ref"});
  const std::size_t t = find_column(header, {"test", "distorted"});
  const std::size_t sc = find_column(header, {"score", "mos", "subjective"});
  if (r < header.size() && t < header.size() && sc < header.size()) {
    col_ref = r;
    col_test = t;
    col_score = sc;
  }
  std::vector<EvaluationRow> rows;
  for (std::size_t i = 0; i < table.rows(); ++i) {
    EvaluationRow row;
    row.line = table.line(i);
    row.reference = trim(table.cell(i, col_ref));
    row.test = trim(table.cell(i, col_test));
    if (row.reference.empty()) fail(row.line, "empty reference path");
    if (row.test.empty()) fail(row.line, "empty test path");
    const std::string cell = trim(table.cell(i, col_score));
    char* end = nullptr;
    row.score = std::strtod(cell.c_str(), &end);
    if (cell.empty() || end != cell.c_str() + cell.size())
      fail(row.line, "score '" + cell.substr(0, 40) + "' is not a number");
    if (!std::isfinite(row.score)) fail(row.line, "score '" + cell.substr(0, 40) + "' is not finite");
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw std::runtime_error(name + ": no data rows after the header");
  return rows;
}

}  // namespace

std::vector<EvaluationRow> parse_evaluation_csv(const std::string& text, const std::string& name) {
  return evaluation_rows(CsvTable::parse(text, name));
}

std::vector<EvaluationRow> read_evaluation_csv(const std::filesystem::path& path) {
  return evaluation_rows(CsvTable::read(path));
}

}  // namespace jt::retarget
