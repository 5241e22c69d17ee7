#include "reference.hpp"

#include "core/enum_names.hpp"
#include "core/errors.hpp"

#include <cctype>
#include <cmath>
#include <vector>

namespace wetdem::verification {

namespace {
constexpr EnumNames<ReferenceKind, 5> reference_kind_names{"kind",
                                                           {{{ReferenceKind::paper, "paper"},
                                                             {ReferenceKind::closed_form, "closed-form"},
                                                             {ReferenceKind::data, "data"},
                                                             {ReferenceKind::golden, "golden"},
                                                             {ReferenceKind::ensemble, "ensemble"}}}};
} // namespace

ReferenceKind parse_reference_kind(const std::string& name, const std::string& where) {
  if (const auto k = reference_kind_names.find(name)) return *k;
  throw InputError(where + ": kind = '" + name + "': allowed " + reference_kind_names.allowed());
}

std::string to_string(ReferenceKind k) {
  return std::string(reference_kind_names.name(k));
}

bool is_regenerable(ReferenceKind k) {
  return k == ReferenceKind::closed_form || k == ReferenceKind::golden;
}

std::string Provenance::field(const std::string& key) const {
  const auto it = fields.find(key);
  return it == fields.end() ? std::string() : it->second;
}

std::string Provenance::summary() const {
  std::string s = to_string(kind) + ", " + field("source");
  for (const char* extra : {"section", "citation", "version", "toolchain"}) {
    const std::string v = field(extra);
    if (!v.empty() && s.find(v) == std::string::npos) s += "; " + std::string(extra) + " " + v;
  }
  return s;
}

namespace {
std::vector<std::string> required_fields(ReferenceKind k) {
  switch (k) {
  case ReferenceKind::paper:
    return {"section"};
  case ReferenceKind::closed_form:
    return {"command"};
  case ReferenceKind::data:
    return {"citation"};
  case ReferenceKind::golden:
    return {"command", "version", "date"};
  case ReferenceKind::ensemble:
    return {"command", "version", "date", "seeds", "toolchain"};
  }
  return {};
}

bool is_non_finite_text(const std::string& cell) {
  std::string lower;
  for (char c : cell)
    if (c != '+' && c != '-') lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower == "nan" || lower == "inf" || lower == "infinity";
}
} // namespace

Provenance parse_provenance(const CsvTable& table) {
  Provenance p;
  for (const std::string& line : table.comments) {
    const auto colon = line.find(':');
    if (colon == std::string::npos || colon == 0) continue;
    std::string key = line.substr(0, colon);
    bool is_key = true;
    for (char& c : key) {
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) is_key = false;
    }
    if (!is_key) continue;
    std::string value = line.substr(colon + 1);
    while (!value.empty() && value.front() == ' ')
      value.erase(0, 1);
    auto& slot = p.fields[key];
    slot = slot.empty() ? value : slot + " " + value; // repeated keys continue the value
  }
  if (p.field("kind").empty())
    throw InputError(table.path +
                     ": provenance: no '# kind: ...' line (paper, closed-form, data, golden or ensemble)");
  p.kind = parse_reference_kind(p.field("kind"), table.path + ": provenance");
  if (p.field("source").empty()) throw InputError(table.path + ": provenance: no '# source: ...' line");
  for (const std::string& key : required_fields(p.kind))
    if (p.field(key).empty())
      throw InputError(table.path + ": provenance: a " + to_string(p.kind) + " reference needs a '# " + key +
                       ": ...' line");
  return p;
}

Reference parse_reference(const std::string& text, const std::string& path) {
  Reference r;
  r.table = parse_csv(text, path);
  r.provenance = parse_provenance(r.table);
  if (r.table.rows.empty()) throw InputError(path + ": reference has no rows");
  for (std::size_t i = 0; i < r.table.rows.size(); ++i)
    for (std::size_t j = 0; j < r.table.columns.size(); ++j) {
      const std::string& cell = r.table.rows[i][j];
      const std::string at =
          path + ":" + std::to_string(r.table.row_lines[i]) + ": column '" + r.table.columns[j] + "'";
      if (cell.empty()) throw InputError(at + ": empty cell; a reference states every value");
      if (is_non_finite_text(cell))
        throw InputError(at + ": '" + cell + "': NaN or infinite values are not allowed in a reference");
    }
  return r;
}

Reference read_reference(const std::string& path) {
  return parse_reference(read_text_file(path, "reference file"), path);
}

} // namespace wetdem::verification
