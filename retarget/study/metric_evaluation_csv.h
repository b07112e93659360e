// The input of `jodtune evaluate`: a CSV of (reference mesh, test mesh, subjective score) rows.
// Read through CsvTable, whose rows keep the line they start on, so every error names it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace jt::retarget {

struct EvaluationRow {
  std::size_t line = 0;  // 1-based line of the file
  std::string reference, test;
  double score = 0.0;
};

// The first non-blank line is the header. Columns named reference (or ref), test (or distorted)
// and score (or mos, subjective), in any case and order, are used when all three are there;
// otherwise the first three columns, in that order. Further columns are ignored. Fields may be
// double-quoted (with "" for a quote); surrounding blanks are trimmed; blank
// lines are skipped. Throws std::runtime_error "NAME: line N: problem" on a malformed row, an empty
// path, a non-numeric or non-finite score, or a file without data rows.
std::vector<EvaluationRow> parse_evaluation_csv(const std::string& text, const std::string& name);
std::vector<EvaluationRow> read_evaluation_csv(const std::filesystem::path& path);

}  // namespace jt::retarget
