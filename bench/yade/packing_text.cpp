#include "packing_text.hpp"

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace wetdem::bench {

std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}


void write_packing_text(const std::string& path, const dem::Packing& packing) {
  const dem::Vec3& L = packing.cell.lengths();
  std::string text = "# wetdem packing: " + std::to_string(packing.particles.size()) +
                     " spheres, x y z r (m)\n# cell " + exact(L.x()) + ' ' + exact(L.y()) + ' ' + exact(L.z()) +
                     '\n';
  for (std::size_t k = 0; k < packing.particles.size(); ++k) {
    const dem::Vec3 x = packing.cell.wrap(packing.particles.position[k]);
    text += exact(x.x()) + ' ' + exact(x.y()) + ' ' + exact(x.z()) + ' ' + exact(packing.particles.radius[k]) +
            '\n';
  }
  io::write_text_atomically(path, text);
}

dem::Packing read_packing_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("packing file '" + path + "': cannot be opened");
  dem::Packing p;
  bool have_cell = false;
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    std::istringstream s(line);
    std::string first;
    if (!(s >> first)) continue;
    const std::string where = "packing file '" + path + "' line " + std::to_string(no);
    if (first[0] == '#') {
      std::string key;
      dem::Vec3 L;
      if (first == "#" && s >> key && key == "cell") {
        if (!(s >> L.x() >> L.y() >> L.z())) throw InputError(where + ": '# cell' needs LX LY LZ (m)");
        p.cell = dem::PeriodicCell(L);
        have_cell = true;
      }
      continue;
    }
    dem::Vec3 x;
    double r = 0;
    std::istringstream row(line);
    if (!(row >> x.x() >> x.y() >> x.z() >> r)) throw InputError(where + ": expected 'x y z r' (m)");
    if (!(r > 0)) throw InputError(where + ": radius must be > 0");
    p.particles.add(x, r);
  }
  if (!have_cell) throw InputError("packing file '" + path + "': no '# cell LX LY LZ' line");
  if (p.particles.empty()) throw InputError("packing file '" + path + "': no spheres");
  p.particles.freeze_all();
  return p;
}

} // namespace wetdem::bench
