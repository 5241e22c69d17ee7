#pragma once
// The one CSV reader of wetdem: the data files in shared/data, the curves wetdem writes, and the harness's
// references and results (verification/csv.hpp keeps its own table type but reads through parse_csv_text).
// The rule:
//   - lines are split at '\n'; each line is trimmed of blanks, tabs and '\r' (CRLF files read the same);
//   - blank lines are skipped;
//   - a line starting with '#' is a comment, kept in order: its text after the '#' and at most one space;
//   - the first other line is the header: column names, none empty, none twice;
//   - every further line is a row of as many cells as the header has names;
//   - cells are separated by commas and trimmed; a cell may be double-quoted (then it may hold commas and
//     blanks, and "" inside the quotes is one quote); no cell spans lines.
// Every error is an InputError naming the source and the line.
#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace wetdem::io {

// A table as read by the rule above: cells as text.
struct CsvText {
  std::vector<std::string> comments;          // without the '#' and one space
  std::vector<std::string> columns;           // header names, unique and not empty
  std::vector<std::vector<std::string>> rows; // rows[i][j]: row i, column j
  std::vector<std::size_t> lines;             // 1-based line of each row in the source
};
// Parses `text` by the rule above; `source` names it in the errors.
CsvText parse_csv_text(std::string_view text, const std::string& source);
// wetdem writes plain cells only (no quoting needed, every file reads the same with any CSV reader):
// InputError naming `source` for a cell with a comma, a quote or a line break.
void require_plain_csv_cell(const std::string& cell, const std::string& source);

class CsvTable {
public:
  // Reads `path`; throws InputError if it cannot be opened or is malformed.
  static CsvTable read(const std::string& path);
  // Parses `text`; `source` names it in error messages (a file name or "<string>").
  static CsvTable parse(std::string_view text, std::string source);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& columns() const { return text_.columns; }
  const std::vector<std::string>& comments() const { return text_.comments; } // without the leading '#'
  std::size_t rows() const { return text_.rows.size(); }

  bool has_column(std::string_view name) const;
  // Index of column `name`; throws InputError listing the columns present.
  std::size_t column_index(std::string_view name) const;
  // The first of `candidates` present in the header; throws InputError naming all candidates otherwise.
  std::string first_present(std::initializer_list<std::string_view> candidates) const;

  const std::string& cell(std::size_t row, std::size_t column) const { return text_.rows.at(row).at(column); }
  // 1-based line number in the source of data row `row`.
  std::size_t line(std::size_t row) const { return text_.lines.at(row); }

  // The column as finite numbers; throws InputError("<file>:<line>: column '<name>': '<text>' is not a finite
  // number") on the first cell that is not.
  std::vector<double> numbers(std::string_view column) const;

  // "<source>:<line>: column '<name>'" for messages about one cell.
  std::string where(std::size_t row, std::string_view column) const;

private:
  std::string source_;
  CsvText text_;
};

} // namespace wetdem::io
