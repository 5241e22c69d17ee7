#include "dem/walls.hpp"

#include "core/errors.hpp"
#include "dem/deterministic_sum.hpp"

#include <tuple>

namespace wetdem::dem {

bool operator<(const WallContact& a, const WallContact& b) {
  return std::tie(a.particle, a.wall) < std::tie(b.particle, b.wall);
}
bool operator==(const WallContact& a, const WallContact& b) {
  return a.particle == b.particle && a.wall == b.wall;
}

namespace {
// Distance from the centre to the wall plane (positive inside the box).
double centre_distance(const Vec3& x, const PeriodicCell& box, int wall) {
  const int k = wall_axis(wall);
  return wall_is_upper(wall) ? box.origin()[k] + box.lengths()[k] - x[k] : x[k] - box.origin()[k];
}
} // namespace

double wall_gap(const Particles& p, const PeriodicCell& box, const WallContact& c) {
  return centre_distance(p.position[c.particle], box, c.wall) - p.radius[c.particle];
}

std::vector<WallContact> find_wall_contacts(const Particles& p, const PeriodicCell& box, double range) {
  require_non_negative("wall contact range", range);
  std::vector<WallContact> out;
  if (box.periodic()) return out;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint8_t w = 0; w < wall_count; ++w)
      if (wall_gap(p, box, WallContact{i, w}) <= range) out.push_back({i, w});
  return out; // built in (particle, wall) order
}

WallTotals& WallTotals::operator+=(const WallTotals& o) {
  InteractionTotals::operator+=(o);
  for (int w = 0; w < wall_count; ++w)
    normal_force[w] += o.normal_force[w];
  return *this;
}

WallTotals wall_contact_forces(const Particles& p, const PeriodicCell& box, const ContactLaw& law, double dt,
                               std::span<const WallContact> contacts, std::span<Vec3> shear,
                               std::span<Vec3> force, std::span<Vec3> torque) {
  const double mu = law.friction_coefficient();
  return deterministic_sum(contacts.size(), WallTotals{}, [&](std::size_t c, WallTotals& t) {
    const WallContact& wc = contacts[c];
    const std::size_t i = wc.particle;
    const double r = p.radius[i];
    const double a = centre_distance(p.position[i], box, wc.wall); // centre to contact point on the plane
    const double overlap = r - a;
    Vec3& fs = shear[c];
    if (overlap <= 0.0) {
      fs.setZero(); // contact lost: history ends
      force[c].setZero();
      torque[c].setZero();
      return;
    }
    const int axis = wall_axis(wc.wall);
    Vec3 n = Vec3::Zero(); // unit normal from the centre towards the wall
    n[axis] = wall_is_upper(wc.wall) ? 1.0 : -1.0;
    const ContactSprings k = law.plane_springs(r); // eq. (1) with R2 -> infinity (dem/walls.hpp), eq. (2)
    // The plane's normal is fixed, so the shear force stays in its tangent plane; the wall moves only along
    // its normal, so the sliding velocity is the particle's contact-point velocity in that plane.
    const Vec3 vc = p.velocity[i] + a * p.angular_velocity[i].cross(n);
    const Vec3 vt = vc - vc.dot(n) * n;
    const ContactResponse res = contact_step(k, mu, overlap, vt, dt, fs); // shear force on the particle
    const double fn = res.normal_force;
    const Vec3 f = -fn * n + fs; // on the particle
    force[c] = f;
    torque[c] = a * n.cross(fs);
    t.normal_force[wc.wall] += fn;
    t.stress_sum.noalias() -= f * (a * n).transpose(); // force on the wall (x) branch centre -> contact
    t.axial_stiffness[axis] += k.kn * a * a;
    t.iso_stiffness += k.kn * a * a / 3.0;
    t.elastic_energy += res.elastic_energy;
    t.force_sum += f.norm();
    t.contacts += 1.0;
  });
}

Vec3 boundary_stress(const WallTotals& t, const PeriodicCell& box) {
  const Vec3& L = box.lengths();
  const Vec3 area(L.y() * L.z(), L.x() * L.z(), L.x() * L.y());
  Vec3 s;
  for (int k = 0; k < 3; ++k)
    s[k] = 0.5 * (t.normal_force[2 * k] + t.normal_force[2 * k + 1]) / area[k];
  return s;
}

} // namespace wetdem::dem
