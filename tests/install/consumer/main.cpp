// A downstream project using the installed model library: headers as <wetdem/<component>/...>.
#include <iomanip>
#include <iostream>
#include <wetdem/closedform/lattice_state.hpp>
#include <wetdem/core/version.hpp>

int main() {
  using namespace wetdem::closedform;
  const auto st = lattice_state(Packing::simple_cubic, ConstantsSource::geometry, 2e-4, 1000.0, 0.0728);
  std::cout << "wetdem " << wetdem::version_string << " critical filling angle " << std::setprecision(9)
            << st.critical_filling_angle << '\n';
  return st.saturation > 0.0 && st.saturation < 1.0 ? 0 : 1;
}
