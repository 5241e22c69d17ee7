#pragma once
// The harness's CSV table: comments (kept, in order), a header of column names, rows of cells kept as text;
// numbers are parsed on request, with an error that names file, line and column. Read and written by the
// one CSV rule of io/csv_table.hpp (quoted cells, '#' comments); the writer writes plain cells only and
// refuses a cell with a comma, a quote or a line break.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace wetdem::verification {

struct CsvTable {
  std::string path;                           // where it was read from (for messages), may be empty
  std::vector<std::string> comments;          // the '#' lines without the leading '#' and one space
  std::vector<std::string> columns;           // header names, unique
  std::vector<std::vector<std::string>> rows; // rows[i][j]: row i, column j (trimmed)
  std::vector<std::size_t> row_lines;         // 1-based line of each row in the file

  std::optional<std::size_t> find_column(const std::string& name) const;
  // Column index; InputError naming the file and the available columns when absent.
  std::size_t column(const std::string& name) const;
  // The cell as a number ("nan", "inf" parse to non-finite values); InputError naming file:line and column
  // when the cell is not a number.
  double number(std::size_t row, std::size_t col) const;
  std::vector<double> numbers(const std::string& name) const;
};

// Parses CSV text; `path` only labels messages. InputError on a missing header, duplicate or empty column
// names, or a row whose cell count differs from the header's.
CsvTable parse_csv(const std::string& text, const std::string& path);
// Reads a file (InputError when it cannot be opened).
CsvTable read_csv(const std::string& path);
// The whole file as text (InputError naming `what` and the path when it cannot be opened).
std::string read_text_file(const std::string& path, const std::string& what = "file");

// Writes comments ('# ' + line; a comment with newlines as several lines), the header and the rows.
std::string to_csv_text(const CsvTable& table);
void write_csv(const std::string& path, const CsvTable& table);

// Shortest text that reads back to the same double (round trip), e.g. "0.1", "1e-12", "nan".
std::string format_number(double value);

} // namespace wetdem::verification
