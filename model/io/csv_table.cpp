#include "io/csv_table.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace wetdem::io {

namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& what) {
  throw InputError(source + ":" + std::to_string(line) + ": " + what);
}

// Splits one line into trimmed fields; a field may be double-quoted with "" as an escaped quote.
std::vector<std::string> split_fields(std::string_view text, const std::string& source, std::size_t line) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (true) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t'))
      ++i;
    std::string field;
    if (i < text.size() && text[i] == '"') {
      ++i;
      bool closed = false;
      while (i < text.size()) {
        if (text[i] == '"') {
          if (i + 1 < text.size() && text[i + 1] == '"') {
            field += '"';
            i += 2;
            continue;
          }
          closed = true;
          ++i;
          break;
        }
        field += text[i++];
      }
      if (!closed) fail(source, line, "unterminated quoted field");
      const auto comma = text.find(',', i);
      if (!trim(text.substr(i, comma == std::string_view::npos ? std::string_view::npos : comma - i)).empty())
        fail(source, line, "text after a closing quote");
      i = comma;
    } else {
      const auto comma = text.find(',', i);
      field = std::string(
          trim(text.substr(i, comma == std::string_view::npos ? std::string_view::npos : comma - i)));
      i = comma;
    }
    fields.push_back(std::move(field));
    if (i == std::string_view::npos) break;
    ++i; // past the comma
  }
  return fields;
}

bool parse_finite(const std::string& text, double& value) {
  if (text.empty()) return false;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  return end == begin + text.size() && errno != ERANGE && std::isfinite(value);
}

} // namespace

CsvTable CsvTable::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), path);
}

CsvText parse_csv_text(std::string_view text, const std::string& source) {
  CsvText t;
  bool have_header = false;
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto eol = text.find('\n', pos);
    const std::string_view raw =
        text.substr(pos, eol == std::string_view::npos ? std::string_view::npos : eol - pos);
    pos = eol == std::string_view::npos ? text.size() + 1 : eol + 1;
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    if (line.front() == '#') {
      std::string_view c = line.substr(1);
      if (!c.empty() && c.front() == ' ') c.remove_prefix(1);
      t.comments.emplace_back(c);
      continue;
    }
    auto fields = split_fields(line, source, line_no);
    if (!have_header) {
      for (std::size_t c = 0; c < fields.size(); ++c) {
        if (fields[c].empty())
          fail(source, line_no, "header column " + std::to_string(c + 1) + " has no name");
        if (std::count(fields.begin(), fields.end(), fields[c]) > 1)
          fail(source, line_no, "header names column '" + fields[c] + "' more than once");
      }
      t.columns = std::move(fields);
      have_header = true;
      continue;
    }
    if (fields.size() != t.columns.size())
      fail(source, line_no,
           std::to_string(fields.size()) + " cells, the header has " + std::to_string(t.columns.size()));
    t.rows.push_back(std::move(fields));
    t.lines.push_back(line_no);
  }
  if (!have_header) throw InputError(source + ": no header line (column names)");
  return t;
}

void require_plain_csv_cell(const std::string& cell, const std::string& source) {
  if (cell.find_first_of(",\"\r\n") != std::string::npos)
    throw InputError(source + ": CSV cell '" + cell + "' contains a comma, quote or newline");
}

CsvTable CsvTable::parse(std::string_view text, std::string source) {
  CsvTable t;
  t.source_ = std::move(source);
  t.text_ = parse_csv_text(text, t.source_);
  return t;
}

bool CsvTable::has_column(std::string_view name) const {
  return std::find(text_.columns.begin(), text_.columns.end(), name) != text_.columns.end();
}

std::size_t CsvTable::column_index(std::string_view name) const {
  const auto& columns = text_.columns;
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it != columns.end()) return static_cast<std::size_t>(it - columns.begin());
  std::string present;
  for (const auto& c : columns)
    present += (present.empty() ? "" : ", ") + c;
  throw InputError(source_ + ": no column '" + std::string(name) + "' (columns: " + present + ")");
}

std::string CsvTable::first_present(std::initializer_list<std::string_view> candidates) const {
  for (const auto c : candidates)
    if (has_column(c)) return std::string(c);
  std::string wanted, present;
  for (const auto c : candidates)
    wanted += (wanted.empty() ? "" : ", ") + std::string(c);
  for (const auto& c : text_.columns)
    present += (present.empty() ? "" : ", ") + c;
  throw InputError(source_ + ": needs one of the columns " + wanted + " (columns: " + present + ")");
}

std::string CsvTable::where(std::size_t row, std::string_view column) const {
  return source_ + ":" + std::to_string(line(row)) + ": column '" + std::string(column) + "'";
}

std::vector<double> CsvTable::numbers(std::string_view column) const {
  const std::size_t c = column_index(column);
  std::vector<double> values(rows());
  for (std::size_t r = 0; r < rows(); ++r)
    if (!parse_finite(text_.rows[r][c], values[r]))
      throw InputError(where(r, column) + ": '" + text_.rows[r][c] + "' is not a finite number");
  return values;
}

} // namespace wetdem::io
