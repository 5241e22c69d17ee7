#include "csv.hpp"

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace wetdem::verification {

namespace {
std::string where(const std::string& path, std::size_t line) {
  return (path.empty() ? std::string("<csv>") : path) + ":" + std::to_string(line);
}
} // namespace

std::optional<std::size_t> CsvTable::find_column(const std::string& name) const {
  for (std::size_t j = 0; j < columns.size(); ++j)
    if (columns[j] == name) return j;
  return std::nullopt;
}

std::size_t CsvTable::column(const std::string& name) const {
  if (auto j = find_column(name)) return *j;
  std::string names;
  for (const auto& c : columns)
    names += (names.empty() ? "" : ", ") + c;
  throw InputError(path + ": no column '" + name + "' (columns: " + names + ")");
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& cell = rows.at(row).at(col);
  std::string lower;
  for (char c : cell)
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::string body = (!lower.empty() && (lower[0] == '-' || lower[0] == '+')) ? lower.substr(1) : lower;
  const double sign = (!lower.empty() && lower[0] == '-') ? -1.0 : 1.0;
  if (body == "nan") return std::nan("");
  if (body == "inf" || body == "infinity") return sign * HUGE_VAL;
  double value = 0.0;
  const char* first = cell.data() + (!cell.empty() && cell[0] == '+' ? 1 : 0);
  const char* last = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (cell.empty() || ec != std::errc() || ptr != last)
    throw InputError(where(path, row_lines.at(row)) + ": column '" + columns.at(col) + "': '" + cell +
                     "' is not a number");
  return value;
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  const std::size_t j = column(name);
  std::vector<double> out(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    out[i] = number(i, j);
  return out;
}

CsvTable parse_csv(const std::string& text, const std::string& path) {
  io::CsvText read = io::parse_csv_text(text, path.empty() ? std::string("<csv>") : path);
  CsvTable t;
  t.path = path;
  t.comments = std::move(read.comments);
  t.columns = std::move(read.columns);
  t.rows = std::move(read.rows);
  t.row_lines = std::move(read.lines);
  return t;
}

std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream f(path);
  if (!f) throw InputError(path + ": cannot open " + what);
  std::ostringstream text;
  text << f.rdbuf();
  return text.str();
}

CsvTable read_csv(const std::string& path) {
  return parse_csv(read_text_file(path, "CSV file"), path);
}

std::string to_csv_text(const CsvTable& table) {
  std::ostringstream out;
  for (const auto& c : table.comments) { // a comment with newlines becomes several '#' lines
    std::istringstream lines(c);
    std::string line;
    while (std::getline(lines, line))
      out << "# " << line << '\n';
    if (c.empty()) out << "#\n";
  }
  auto write_row = [&out, &table](const std::vector<std::string>& cells) {
    for (std::size_t j = 0; j < cells.size(); ++j) {
      io::require_plain_csv_cell(cells[j], table.path);
      out << (j ? "," : "") << cells[j];
    }
    out << '\n';
  };
  write_row(table.columns);
  for (const auto& r : table.rows)
    write_row(r);
  return out.str();
}

void write_csv(const std::string& path, const CsvTable& table) {
  const std::string text = to_csv_text(table);
  io::write_text_atomically(path, text);
}

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

} // namespace wetdem::verification
