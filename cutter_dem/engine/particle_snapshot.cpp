#include "cutter_dem/engine/particle_snapshot.hpp"

namespace drillsim::dem {

ParticleSnapshot ParticleSnapshot::of(const World& w) {
  ParticleSnapshot s;
  s.time = w.time();
  // Sized once (a snapshot is kept until the run's outputs are written: no doubling's slack); each view
  // of the world is freed before the next is made, the largest (the bonds, with their properties) first.
  {
    const std::vector<World::BondView> bonds = w.bonds();
    s.bond_a.reserve(bonds.size()); s.bond_b.reserve(bonds.size());
    s.bond_normal.reserve(bonds.size()); s.bond_shear.reserve(bonds.size());
    for (const auto& b : bonds) {
      s.bond_a.push_back(static_cast<std::uint32_t>(w.index_of(b.a)));
      s.bond_b.push_back(static_cast<std::uint32_t>(w.index_of(b.b)));
      s.bond_normal.push_back(b.forces.normal);
      s.bond_shear.push_back(b.forces.shear);
    }
  }
  const Particles& P = w.particles();
  s.x = P.x; s.y = P.y; s.radius = P.radius; s.vx = P.vx; s.vy = P.vy;
  s.id.assign(P.id.begin(), P.id.end());
  {
    const std::vector<World::ContactView> contacts = w.contacts();
    s.contact_a.reserve(contacts.size()); s.contact_b.reserve(contacts.size());
    s.contact_normal.reserve(contacts.size()); s.contact_shear.reserve(contacts.size());
    s.contact_bonded.reserve(contacts.size());
    for (const auto& c : contacts) {
      s.contact_a.push_back(static_cast<std::uint32_t>(w.index_of(c.a)));
      s.contact_b.push_back(static_cast<std::uint32_t>(w.index_of(c.b)));
      s.contact_normal.push_back(c.normal);
      s.contact_shear.push_back(c.shear);
      s.contact_bonded.push_back(c.bonded ? 1 : 0);
    }
  }
  return s;
}

void write_particle_snapshot(h5::Writer& w, const std::string& group, const ParticleSnapshot& s) {
  w.write(group + "/x_m", s.x);
  w.write(group + "/y_m", s.y);
  w.write(group + "/radius_m", s.radius);
  w.write(group + "/vx_m_per_s", s.vx);
  w.write(group + "/vy_m_per_s", s.vy);
  w.write_int(group + "/id", {s.id.begin(), s.id.end()});
  w.write_int(group + "/bond_a", {s.bond_a.begin(), s.bond_a.end()});
  w.write_int(group + "/bond_b", {s.bond_b.begin(), s.bond_b.end()});
  w.attribute(group, "time_s", s.time);
}

}  // namespace drillsim::dem
