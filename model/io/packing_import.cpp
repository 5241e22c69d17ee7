#include "io/packing_import.hpp"

#include "core/errors.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace wetdem::io {

namespace {

// The line without its '#' comment, split at blanks and commas.
std::vector<std::string_view> fields_of(std::string_view line) {
  if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  std::vector<std::string_view> f;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == ',' || line[i] == '\r'))
      ++i;
    std::size_t j = i;
    while (j < line.size() && !(line[j] == ' ' || line[j] == '\t' || line[j] == ',' || line[j] == '\r'))
      ++j;
    if (j > i) f.push_back(line.substr(i, j - i));
    i = j;
  }
  return f;
}

std::string at(const std::string& source, std::size_t line) {
  return source + ":" + std::to_string(line);
}

double number(std::string_view text, const std::string& where, const char* what) {
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
    throw InputError(where + ": " + what + " '" + std::string(text) + "' is not a finite number");
  return v;
}

void add_sphere(ImportedPacking& p, double x, double y, double z, double r, const std::string& where,
                std::size_t line) {
  if (!(r > 0.0)) throw InputError(where + ": radius " + std::to_string(r) + ": allowed: a radius > 0");
  p.centre.push_back({x, y, z});
  p.radius.push_back(r);
  p.line.push_back(line);
}

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto end = text.find('\n', start);
    lines.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return lines;
}

ImportedPacking parse_xyzr(std::string_view text, const std::string& source) {
  ImportedPacking p;
  const auto lines = lines_of(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const auto f = fields_of(lines[k]);
    if (f.empty()) continue;
    const std::string where = at(source, k + 1);
    if (f.size() < 4)
      throw InputError(where + ": " + std::to_string(f.size()) + " numbers: allowed: x y z r");
    add_sphere(p, number(f[0], where, "x"), number(f[1], where, "y"), number(f[2], where, "z"),
               number(f[3], where, "r"), where, k + 1);
  }
  if (p.radius.empty()) throw InputError(source + ": no spheres (expected lines 'x y z r')");
  return p;
}

// LAMMPS data file (read_data): a title line, header keywords, then sections headed by a keyword line.
ImportedPacking parse_lammps(std::string_view text, const std::string& source) {
  ImportedPacking p;
  const auto lines = lines_of(text);
  std::array<double, 3> lo{}, hi{};
  std::array<bool, 3> have_box{};
  long long atoms = -1;
  std::size_t k = 1; // line 1 is the title
  for (; k < lines.size(); ++k) {
    const auto f = fields_of(lines[k]);
    if (f.empty()) continue;
    const std::string where = at(source, k + 1);
    if (f.size() == 2 && f[1] == "atoms") {
      atoms = static_cast<long long>(number(f[0], where, "atom count"));
    } else if (f.size() == 4 && f[2].size() == 3 && f[2][1] == 'l' && f[2][2] == 'o' &&
               (f[2][0] == 'x' || f[2][0] == 'y' || f[2][0] == 'z')) {
      const int a = f[2][0] - 'x';
      lo[a] = number(f[0], where, "box low");
      hi[a] = number(f[1], where, "box high");
      if (!(hi[a] > lo[a])) throw InputError(where + ": box " + std::string(f[2]) + ": allowed: hi > lo");
      have_box[a] = true;
    } else if (f[0] == "Atoms") {
      // write_data names the style in the comment: "Atoms # sphere"
      const auto hash = lines[k].find('#');
      const auto style = hash == std::string_view::npos ? std::vector<std::string_view>{}
                                                        : fields_of(lines[k].substr(hash + 1));
      if (!style.empty() && style[0] != "sphere")
        throw InputError(where + ": Atoms # " + std::string(style[0]) + ": allowed: atom_style sphere");
      ++k;
      break;
    } else if (std::isalpha(static_cast<unsigned char>(f[0][0])) != 0) {
      // another section (Velocities, Masses, ...) before Atoms: skip its rows up to the next keyword
      continue;
    }
  }
  if (atoms < 0)
    throw InputError(source + ": no 'N atoms' header line (a LAMMPS data file, atom_style sphere)");
  for (; k < lines.size() && static_cast<long long>(p.radius.size()) < atoms; ++k) {
    const auto f = fields_of(lines[k]);
    if (f.empty()) continue;
    const std::string where = at(source, k + 1);
    if (std::isalpha(static_cast<unsigned char>(f[0][0])) != 0) break; // the next section
    if (f.size() < 7)
      throw InputError(
          where + ": " + std::to_string(f.size()) +
          " columns: allowed: atom_style sphere rows 'id type diameter density x y z [ix iy iz]'");
    const double diameter = number(f[2], where, "diameter");
    add_sphere(p, number(f[4], where, "x"), number(f[5], where, "y"), number(f[6], where, "z"),
               diameter / 2.0, where, k + 1);
    p.density.push_back(number(f[3], where, "density"));
  }
  if (static_cast<long long>(p.radius.size()) != atoms)
    throw InputError(source + ": the header says " + std::to_string(atoms) +
                     " atoms, the Atoms section has " + std::to_string(p.radius.size()));
  if (atoms == 0) throw InputError(source + ": no spheres (0 atoms)");
  if (have_box[0] && have_box[1] && have_box[2]) {
    p.box_lo = lo;
    p.box_hi = hi;
  }
  return p;
}

} // namespace

PackingFormat parse_packing_format(std::string_view name) {
  if (name == "xyzr" || name == "yade") return PackingFormat::xyzr;
  if (name == "lammps") return PackingFormat::lammps;
  throw InputError("packing file format '" + std::string(name) + "': allowed: xyzr (alias yade), lammps");
}

PackingFormat packing_format_of(const std::filesystem::path& file) {
  const auto ext = file.extension().string();
  return ext == ".data" || ext == ".lmp" || ext == ".lammps" ? PackingFormat::lammps : PackingFormat::xyzr;
}

ImportedPacking parse_packing_text(std::string_view text, PackingFormat format, const std::string& source) {
  return format == PackingFormat::lammps ? parse_lammps(text, source) : parse_xyzr(text, source);
}

ImportedPacking read_packing_file(const std::filesystem::path& file, PackingFormat format) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be opened (a packing file)");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_packing_text(s.str(), format, file.string());
}

} // namespace wetdem::io
