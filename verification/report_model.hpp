#pragma once
// The report of a verify run as data: filled once from the case outcomes (build_report_model), then only
// formatted by the Markdown and the HTML renderer (report_render.hpp). Every judgement - a case's regression
// gate, its validation verdict, which rows a table shows, how a number is written - is made here, once.
#include "case_spec.hpp"
#include "runner.hpp"

#include <string>
#include <utility>
#include <vector>

namespace wetdem::verification {

struct CaseReport {
  CaseSpec spec;
  CaseOutcome outcome;
};

struct ReportInfo {
  std::string version;        // wetdem version
  std::string tier;           // "fast", "full" or "selected cases"
  std::string root;           // repository root
  std::string date_utc;       // when the report was written, "2026-12-23 14:05:07 UTC"
  std::string commit;         // git commit the binary was built from ("-dirty": uncommitted changes)
  std::string compiler;       // the compiler that built it
  std::string host;           // the machine that ran the cases
  double wall_seconds = -1.0; // wall time of the verify process; < 0: unknown
};

// A number for a reader: its shortest round-trip text (std::to_chars) when that has at most `digits`
// significant digits, else rounded to `digits` (1078.7315, never 1078.7314999999999); "—" for NaN.
std::string display_number(double v, int digits = 7);

// The regression gate of a case: its gated comparisons against goldens, closed forms, bands and gated paper
// rows. word: "FAIL" (a failed row, a failed run or a comparison error), "pass", "skipped" (every gated row
// is a bitwise golden of another toolchain) or "none" (the case gates nothing: reported rows only).
struct Gate {
  std::string word;
  int pass = 0, fail = 0, skipped = 0, reported = 0;
  std::string counts() const; // "214 pass, 0 fail, 3 skipped, 8 reported"
};
Gate regression_gate(const CaseOutcome& o);

// The validation verdict of a case, from its comparisons with the paper and with measured data (references
// of kind paper or data, gated or reported; bitwise-skipped rows never count): "outside" when any of them
// lies outside its stated tolerance (a missing or non-numeric value is outside), "inside" when all lie
// within, "n/a" when the case compares with neither. A model comparison case (label comparison) without
// paper or data rows is judged by its reported rows against the other model. Where a reported row sets the
// reference against our seed band (ComparisonSpec::band) the verdict also counts how many references lie
// outside that band: the second reading of the same comparison, never a softer verdict.
enum class VerdictWord { inside, outside, not_applicable };
struct Verdict {
  VerdictWord word = VerdictWord::not_applicable;
  std::string basis;                // "paper/data" or "other model"; empty for n/a
  int compared = 0, outside = 0;    // rows against the basis; of them outside their tolerance
  int banded = 0, outside_band = 0; // rows with a band reading; of them with the reference outside our band
  std::string text() const;         // "inside" | "outside" | "n/a"
  std::string
  detail() const; // "7 of 8 outside the paper/data tolerance; 5 of 8 references outside our seed band"
};
Verdict validation_verdict(Label label, const CaseOutcome& o);

// The tone of a cell, which a renderer shows as colour or emphasis; never more than that.
enum class Tone { plain, pass, fail, outside, muted }; // outside: a validation verdict or reported row

struct Cell {
  Cell() = default;
  Cell(std::string text_, Tone tone_ = Tone::plain, std::string link_ = "", std::string detail_ = "")
      : text(std::move(text_)), tone(tone_), link(std::move(link_)), detail(std::move(detail_)) {}
  std::string text;
  Tone tone = Tone::plain;
  std::string link;   // an anchor of this report ("case-psd-study-small"), or empty
  std::string detail; // shown after the text, smaller
};

struct Table {
  std::vector<std::string> head;
  std::vector<std::vector<Cell>> rows;
};

struct Figure {
  std::string title;
  std::string png, svg, script; // relative to the report folder; png and svg empty when not rendered
  std::string message;          // why it was not rendered
};

struct CaseSection {
  std::string name, anchor;
  Gate gate;
  Verdict verdict;
  std::string heading; // "pass (gate), validation outside"
  std::string shows;
  std::string facts;     // tier, label, run time, the gate's counts, the verdict's detail
  std::string reproduce; // the command that reruns the case
  std::string where;     // "commands in cases/<name>/case.toml, output in <name>/"
  std::vector<std::string> commands;
  std::string notes;
  std::vector<std::string> errors; // run failure, comparison error
  Table deviations;                // empty when the case compares nothing
  bool deviations_folded = false;  // a passing case inside its tolerances: the table folded away (<details>)
  std::vector<std::string> references;
  std::vector<Figure> figures;
};

struct LabelSection {
  Label label;
  std::string title, anchor;
  std::vector<CaseSection> cases;
  std::string empty_text; // shown when `cases` is empty
};

// Tables 1 and 2 of Wang & Li (2015) side by side (issue #15): one row per (sample, quantity), three value
// columns - the paper, wetdem's physics, wetdem with the paper's platform emulated - collected from every
// reported or gated row against reference/paper/table1-*.csv or table2-*.csv. A row belongs to the platform
// column when its result file's name contains "platform" (cases/psd-study-paper-size: vg-platform-s1.csv),
// else to the wetdem column. Per case a cell shows the case's first row and, when the case compares several
// result files for that cell (its seeds, numberings and MaxMe settings), their range [min, max] with the
// count; a row set against an ensemble band (ComparisonSpec::band) adds that band. The rows of the blocks of
// one group (ComparisonSpec::group) are one band instead: mean +- sd [min, max; N runs], named by the group
// (a result file counts once per group). A result file named
// *-fit-sr* (eq. 14 fitted with Theta = Sr) is listed apart from the case's other fits. Several cases in one
// cell are listed one after the other, each named. Empty when no case compares with those tables.
struct PaperTable {
  std::string title, anchor;
  std::string note; // what the columns are
  Table table;      // head: sample, quantity, paper, wetdem, wetdem with the paper's platform
};
std::vector<PaperTable> paper_tables(const std::vector<CaseReport>& cases);

struct ReportModel {
  std::string title;
  std::vector<std::pair<std::string, std::string>> header; // (what, value): date, commit, compiler, ...
  Cell outcome;       // "all passed" | "2 FAILED", with the counts as detail
  std::string method; // how a quantity passes and what a verdict means
  Table summary;      // one row per case: case (linked), label, regression gate, verdict, run time
  std::vector<PaperTable> paper_tables; // Tables 1 and 2 in three columns, where cases compare with them
  std::vector<LabelSection> sections;
};

ReportModel build_report_model(const std::vector<CaseReport>& cases, const ReportInfo& info);

// One line of a deviation table: a single compared quantity, or the worst of a long curve.
struct TableLine {
  std::string quantity, value, reference, deviation, relative, tolerance, ratio, status;
};
// Curves longer than `max_rows` points collapse to one line per column (the worst |deviation| / tolerance).
std::vector<TableLine> deviation_table(const CaseOutcome& outcome, std::size_t max_rows = 12);

} // namespace wetdem::verification
