#pragma once
// A case: cases/<name>/case.toml. What it shows, its tier and label, the commands that produce its results,
// the comparisons against stored references and the figures drawn beside them. See cases/README.md for the
// format; every key is checked (unknown keys are errors, so a typo cannot switch a comparison off).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wetdem::verification {

// Nested tiers: fast (CI and ctest's default) < full (the paper's cases at the paper's sizes, label heavy) <
// study (wetdem's own studies at scale, e.g. the speed/accuracy grid; label heavy). A tier selects its cases
// and those of the tiers below it.
enum class Tier { fast, full, study };
// verification: a model against its own closed form or golden runs (round-off) | validation: against the
// paper or measured data | comparison: one model against another (exact Young-Laplace against the toroidal
// closed form). The developers' guide keeps code verification and model comparison apart in names, labels and
// reports.
enum class Label { verification, validation, comparison };
inline constexpr Label all_labels[] = {Label::verification, Label::comparison, Label::validation};
std::string to_string(Tier t);
std::string to_string(Label l);
Tier parse_tier(const std::string& name); // InputError naming the allowed values

struct ColumnSpec {
  std::string name;           // column in the result file
  std::string reference_name; // column in the reference file (defaults to name)
  double rel = 0.0;           // relative tolerance
  double abs = 0.0;           // absolute floor: pass when |value - ref| <= max(rel |ref|, abs)
  // Against a seed ensemble (a reference of kind ensemble): the band half-width in ensemble standard
  // deviations; pass when |value - mean| <= max(k sd, abs). 0 for every other reference
  // (docs/reproducibility.md).
  double k = 0.0;
};

struct ComparisonSpec {
  std::string result;          // path relative to the case output folder
  std::string reference;       // path relative to the repository root
  std::string key;             // key column in the result
  std::string reference_key;   // key column in the reference (defaults to key)
  double key_tolerance = 1e-9; // relative; numeric keys match when |k - k_ref| <= key_tolerance |k_ref|
  bool gate = true;            // false: deviations are reported, never fail
  std::vector<ColumnSpec> columns;
  std::size_t line = 0; // where the comparison starts in case.toml
  // A golden run of a random packing, exact only on the toolchain that recorded it (its `# toolchain:` and
  // `# build:` lines): compared only there (ctest label bitwise), skipped with the reason elsewhere.
  bool bitwise = false;
  // Optional: a seed ensemble of this case's result (reference/ensemble/...), to state where the reference
  // (a paper value) lies in the model's own scatter at this size: inside or outside mean +- band_k sd.
  std::string band;
  double band_k = 0.0;
  // Optional: the name of a set of runs that belong together (e.g. "platform, 3 seeds x 3 numberings"): in
  // the report's Tables 1 and 2 the rows of every block with the same group in a case are one band, shown
  // as mean +- sd [min, max; N runs] (report_model.hpp, paper_tables). Never changes a comparison.
  std::string group{};
};

enum class SeriesData { result, reference };
struct SeriesSpec {
  SeriesData data = SeriesData::result;
  std::string file; // result: relative to the output folder; reference: relative to the root
  std::string x, y; // column names
  double x_scale = 1.0, y_scale = 1.0; // plotted value = column * scale (e.g. Pa -> kPa: 1e-3)
  std::string title;
  std::string style; // lines | dashed | points | linespoints
  std::string color; // optional gnuplot colour ("#1f77b4", "dark-red"); empty: gnuplot's cycle
};

struct FigureSpec {
  std::string name;  // file stem: <name>.png, <name>.gp
  std::string title; // the paper's figure number first: "Fig. 6: ..."
  std::string xlabel, ylabel;
  bool logx = false, logy = false;
  std::optional<std::pair<double, double>> xrange, yrange;
  // Where the key goes: "top left" | "top right" | "bottom left" | "bottom right" (inside the axes),
  // "outside" (below the axes, never over data; the default) | "off".
  std::string legend = "outside";
  std::vector<SeriesSpec> series;
};

// A scene the run step writes from a template (case.toml [[scene]]): the template's text with the case's
// variables substituted, as <out>/<file>, before the first command runs.
struct SceneFromTemplate {
  std::string template_file;                 // relative to the case folder
  std::string file;                          // the scene's file name in the output folder (expanded)
  std::map<std::string, std::string> values; // variable -> value, e.g. d_mm -> 0.2
};

// "{name}" -> value for each variable in `values`; every other brace is left as it is (TOML inline tables,
// the run step's own placeholders {wetdem} {out} {case} {root}).
std::string expand_variables(const std::string& text, const std::map<std::string, std::string>& values);

struct CaseSpec {
  std::string name;  // the folder name
  std::string path;  // .../cases/<name>/case.toml
  std::string dir;   // .../cases/<name>
  std::string shows; // one sentence
  std::string notes; // optional: what the reader must know (e.g. why a paper number differs)
  Tier tier = Tier::fast;
  Label label = Label::verification;
  std::optional<std::int64_t> seed;
  double timeout_s = 0.0; // wall-time limit of the run step, s; 0: the tier's default (runner.hpp)
  // The seed ensemble behind the case's bands (`wetdem reference update --case NAME --ensemble`): seeds
  // ensemble_first_seed, +1, ... (ensemble_members of them, skipping ensemble_exclude), each the whole case
  // with every scene's seed replaced. 0 members: the case has no ensemble.
  int ensemble_members = 0;
  std::int64_t ensemble_first_seed = 101;
  // Seeds left out of the ensemble (the next ones are taken instead), each with its reason in case.toml: a
  // preparation that does not finish is a finding, not a member (leaving it out censors the ensemble, said).
  std::vector<std::int64_t> ensemble_exclude;
  std::vector<std::string> ensemble_exclude_reasons; // per excluded seed, "" when given as a bare integer
  // Each command is an argument vector; placeholders {wetdem} {out} {case} {root} are substituted.
  std::vector<std::vector<std::string>> run;
  std::vector<SceneFromTemplate> scenes;
  std::vector<ComparisonSpec> comparisons;
  std::vector<FigureSpec> figures;
};

// Parses and checks a case file; the case name is the name of its folder. Copies are expanded here (docs/
// extending.md): `for = { name = [values...], ... }` declares the case's variables; a run command, a
// [[compare]] block or a [[scene]] that mentions {name} stands for one copy per combination of the
// variables it mentions (the variables in alphabetical order, the last one varying fastest; values in the
// order written; consecutive [[compare]] blocks over the same variables repeat as a group, one combination
// after the other), and [compare_defaults] gives every [[compare]] block the keys it does not set. InputError
// "<file>:<line>: key
// '<key>': <what is wrong>" on TOML syntax errors, missing or unknown keys, wrong types, bad values.
CaseSpec parse_case_spec(const std::string& path);
CaseSpec parse_case_spec_text(const std::string& text, const std::string& path, const std::string& name);

} // namespace wetdem::verification
