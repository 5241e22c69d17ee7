// Tables 1 and 2 of Wang & Li (2015) and the porosities of Fig. 13's caption in three columns
// (report_model.hpp, paper_tables): the paper, wetdem's physics and wetdem with the paper's platform, from
// the rows the cases compare with those references.
#include "report_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>

namespace wetdem::verification {

namespace {
// 1, 2 or 3 for a row against reference/paper/table1-*.csv, table2-*.csv or fig13-*.csv (its source: "FILE
// (provenance)"), else 0.
int paper_table_of(const ComparisonRow& r) {
  if (r.reference_kind != ReferenceKind::paper || r.status == Status::skipped) return 0;
  const std::string file = r.source.substr(0, r.source.find(" ("));
  const std::string name = file.substr(file.rfind('/') + 1);
  if (name.rfind("table1-", 0) == 0) return 1;
  if (name.rfind("table2-", 0) == 0) return 2;
  if (name.rfind("fig13-", 0) == 0) return 3;
  return 0;
}

// Fig. 13 prints no VG parameters: its table takes the fits of the cases that compare with its porosities
// from their golden rows (result vg-*.csv, key "friction-<angle>-deg"), with the paper's cell "not printed".
bool fig13_fit_row(const ComparisonRow& r) {
  const std::string name = r.result.substr(r.result.rfind('/') + 1);
  return r.reference_kind == ReferenceKind::golden && r.status != Status::skipped &&
         name.rfind("vg-", 0) == 0 && (r.column == "alpha_per_cm" || r.column == "n") &&
         r.key.rfind("friction-", 0) == 0;
}

// "friction-10-deg" -> "10" (the key of Fig. 13's porosity rows).
std::string fig13_key(const std::string& key) {
  const std::string k = key.substr(std::string("friction-").size());
  return k.substr(0, k.rfind("-deg"));
}

bool platform_reading(const ComparisonRow& r) {
  return r.result.substr(r.result.rfind('/') + 1).find("platform") != std::string::npos;
}

// Who a value is from: the case, and the fit when the result is eq. (14) fitted with Theta = Sr (saturated 1,
// residual 0 held: a result file named *-fit-sr*) rather than with both fitted.
// A row of a grouped block (ComparisonSpec::group) adds the group's name.
std::string source_label(const ComparisonRow& r) {
  const bool sr = r.result.substr(r.result.rfind('/') + 1).find("-fit-sr") != std::string::npos;
  return r.case_name + (r.group.empty() ? "" : ", " + r.group) + (sr ? ", fit Theta = Sr" : "");
}

constexpr std::array<std::pair<const char*, const char*>, 4> quantities{
    {{"alpha_per_cm", "alpha (1/cm)"},
     {"n", "n"},
     {"r_squared", "R^2"},
     {"air_entry_kPa", "air entry (kPa)"}}};

// The printed order: alpha, n, R^2, air entry, then any other column by name.
int quantity_rank(const std::string& column) {
  for (std::size_t i = 0; i < quantities.size(); ++i)
    if (column == quantities[i].first) return static_cast<int>(i);
  return static_cast<int>(quantities.size());
}

std::string quantity_text(const std::string& column) {
  const int i = quantity_rank(column);
  return i < static_cast<int>(quantities.size()) ? quantities[static_cast<std::size_t>(i)].second : column;
}

// "psd1" -> "PSD 1", Table 2's "a" -> "sample A", Fig. 13's generation friction "10" -> "10 deg"; anything
// else as written.
std::string sample_text(int table, const std::string& key) {
  if (table == 3) return key + " deg";
  if (key.rfind("psd", 0) == 0 && key.size() > 3) return "PSD " + key.substr(3);
  if (table == 2 && key.size() == 1 && key[0] >= 'a' && key[0] <= 'z')
    return "sample " + std::string(1, static_cast<char>(key[0] - 'a' + 'A'));
  return key;
}

// "8-seed band [0.0137, 0.016]" out of the note of a row set against an ensemble band (compare.cpp,
// band_position), or "".
std::string ensemble_band(const std::string& note) {
  const auto at = note.find("-seed band [");
  if (at == std::string::npos) return "";
  const auto space = note.rfind(' ', at);
  const auto start = space == std::string::npos ? 0 : space + 1;
  const auto end = note.find(']', at);
  return end == std::string::npos ? "" : note.substr(start, end - start + 1);
}

// One case's rows for one cell and one fit, one per result file (a repeated comparison of the same file
// counts once).
struct Contribution {
  std::string label;    // source_label
  bool grouped = false; // the rows of a group (ComparisonSpec::group): one band
  std::vector<const ComparisonRow*> rows;
};

// A group's runs as one band: "mean +- sd [min, max; N runs]" over the finite values (sample sd, n - 1),
// "; K missing" when some run gave no number.
std::string band_text(const std::vector<const ComparisonRow*>& rows) {
  std::vector<double> v;
  for (const auto* r : rows)
    if (std::isfinite(r->value)) v.push_back(r->value);
  const std::size_t missing = rows.size() - v.size();
  const std::string tail = missing ? "; " + std::to_string(missing) + " missing" : "";
  if (v.empty()) return "—" + (tail.empty() ? "" : " [" + tail.substr(2) + "]");
  if (v.size() == 1) return display_number(v.front(), 4) + (tail.empty() ? "" : " [1 run" + tail + "]");
  double mean = 0.0;
  for (double x : v)
    mean += x / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v)
    ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return display_number(mean, 4) + " ± " + display_number(sd, 2) + " [" + display_number(*lo, 4) + ", " +
         display_number(*hi, 4) + "; " + std::to_string(v.size()) + " runs" + tail + "]";
}

std::string contribution_text(const Contribution& c) {
  if (c.grouped) return band_text(c.rows) + " (" + c.label + ")";
  const ComparisonRow& first = *c.rows.front();
  std::string s = display_number(first.value, 4);
  if (c.rows.size() > 1) {
    const auto [lo, hi] = std::minmax_element(
        c.rows.begin(), c.rows.end(), [](const auto* a, const auto* b) { return a->value < b->value; });
    s += " [" + display_number((*lo)->value, 4) + ", " + display_number((*hi)->value, 4) + "; " +
         std::to_string(c.rows.size()) + " runs]";
  }
  if (const std::string band = ensemble_band(first.note); !band.empty()) s += " (" + band + ")";
  return s + " (" + c.label + ")";
}

Cell reading_cell(const std::vector<Contribution>& contributions) {
  if (contributions.empty()) return {"—", Tone::muted};
  std::string s;
  for (const auto& c : contributions)
    s += (s.empty() ? "" : "; ") + contribution_text(c);
  return {s};
}

void add_row(std::vector<Contribution>& cell, const ComparisonRow& r) {
  const std::string label = source_label(r);
  auto it =
      std::find_if(cell.begin(), cell.end(), [&label](const Contribution& c) { return c.label == label; });
  if (it == cell.end()) {
    cell.push_back({label, !r.group.empty(), {&r}});
    return;
  }
  const bool seen = std::any_of(it->rows.begin(), it->rows.end(),
                                [&r](const ComparisonRow* x) { return x->result == r.result; });
  if (!seen) it->rows.push_back(&r);
}

struct Entry {
  double paper = 0.0;
  std::vector<Contribution> wetdem, platform;
};
// (sample key, quantity rank, column): the table's row order.
using EntryKey = std::tuple<std::string, int, std::string>;

constexpr int table_count = 3;

const char* table_title(int table) {
  if (table == 3)
    return "Fig. 13: initial porosities and VG fits of the four generation friction angles (section 4.2)";
  return table == 1 ? "Table 1: van Genuchten fits of the four PSDs (section 4.1)"
                    : "Table 2: van Genuchten fits of the three grain sizes (section 4.3)";
}

// What a table adds to the common note: Fig. 13's caption prints porosities only.
const char* table_note(int table) {
  return table == 3 ? " Fig. 13: the paper prints the porosities of samples A-D (its caption) and no VG "
                      "parameters; the porosity is the packing's, the same in both readings of one packing. "
                      "Its VG rows are the fits the case gates against its golden runs (every seed and, "
                      "for the platform, every numbering), compared with nothing of the paper."
                    : "";
}
} // namespace

std::vector<PaperTable> paper_tables(const std::vector<CaseReport>& cases) {
  std::array<std::map<EntryKey, Entry>, table_count> entries;
  for (const auto& cr : cases) {
    bool fig13 = false;
    for (const auto& r : cr.outcome.rows) {
      const int table = paper_table_of(r);
      if (!table) continue;
      fig13 = fig13 || table == 3;
      auto [it, fresh] = entries[static_cast<std::size_t>(table - 1)].try_emplace(
          {r.key, quantity_rank(r.column), r.column});
      if (fresh) it->second.paper = r.reference;
      add_row(platform_reading(r) ? it->second.platform : it->second.wetdem, r);
    }
    if (!fig13) continue;
    for (const auto& r : cr.outcome.rows) {
      if (!fig13_fit_row(r)) continue;
      auto& e = entries[2][{fig13_key(r.key), quantity_rank(r.column), r.column}];
      e.paper = std::nan("");
      add_row(platform_reading(r) ? e.platform : e.wetdem, r);
    }
  }
  std::vector<PaperTable> out;
  for (int table = 1; table <= table_count; ++table) {
    const auto& rows = entries[static_cast<std::size_t>(table - 1)];
    if (rows.empty()) continue;
    PaperTable t;
    t.title = table_title(table);
    t.anchor = "paper-table-" + std::to_string(table);
    t.note = "paper: Wang & Li (2015) as printed (reference/paper/). wetdem: wetdem's physics (a bridge at "
             "every pair within rupture, each end its own filling angle). wetdem with the paper's platform: "
             "Yade's behaviours emulated ([bridges] network = \"contacts\", [fusion] angle_rule = "
             "\"yade-id-order\", [packing] numbering; docs/yade.md, docs/platform-study.md): the rows of "
             "result files named *platform*. Each value names its case (its size and settings are in its "
             "section); [min, max; N runs] is the range over the case's result files for that cell (seeds, "
             "numberings, MaxMe); a named group of runs (e.g. \"platform, 3 seeds x 3 numberings\") is one "
             "band, mean ± sd [min, max; N runs] (sample sd); an N-seed band is the case's ensemble band "
             "(mean +- k sd). \"fit Theta = "
             "Sr\": eq. (14) fitted to Sr itself (saturated 1, residual 0 held); else both are fitted.";
    t.note += table_note(table);
    t.table.head = {"sample", "quantity", "paper", "wetdem", "wetdem with the paper's platform"};
    for (const auto& [key, e] : rows)
      t.table.rows.push_back({{sample_text(table, std::get<0>(key))},
                              {quantity_text(std::get<2>(key))},
                              {std::isnan(e.paper) ? "not printed" : display_number(e.paper)},
                              reading_cell(e.wetdem),
                              reading_cell(e.platform)});
    out.push_back(std::move(t));
  }
  return out;
}

} // namespace wetdem::verification
