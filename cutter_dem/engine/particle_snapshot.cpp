#include "cutter_dem/engine/particle_snapshot.hpp"

namespace drillsim::dem {

ParticleSnapshot ParticleSnapshot::of(const World& w) {
  ParticleSnapshot s;
  s.time = w.time();
  // Sized once (a snapshot is kept until the run's outputs are written: no doubling's slack), and read
  // from the world's arrays in place, without copying the world's views (World::bonds(): 104 B per bond
  // with its properties, 203 B per particle of a bonded specimen, was the cut's memory peak; contacts():
  // 32 B per pair, issue 17 item 4). The same values in the same order as those views.
  const std::size_t nb = w.bond_count();
  s.bond_a.reserve(nb); s.bond_b.reserve(nb); s.bond_normal.reserve(nb); s.bond_shear.reserve(nb);
  w.for_each_intact_bond([&](ParticleId a, ParticleId b, const BondForces& f, const BondProperties&) {
    s.bond_a.push_back(static_cast<std::uint32_t>(w.index_of(a)));
    s.bond_b.push_back(static_cast<std::uint32_t>(w.index_of(b)));
    s.bond_normal.push_back(f.normal);
    s.bond_shear.push_back(f.shear);
  });
  const Particles& P = w.particles();
  s.x = P.x; s.y = P.y; s.radius = P.radius; s.vx = P.vx; s.vy = P.vy;
  s.id.assign(P.id.begin(), P.id.end());
  const std::size_t nc = w.contact_count();
  s.contact_a.reserve(nc); s.contact_b.reserve(nc);
  s.contact_normal.reserve(nc); s.contact_shear.reserve(nc); s.contact_bonded.reserve(nc);
  w.for_each_contact([&](const World::ContactView& c) {
    s.contact_a.push_back(static_cast<std::uint32_t>(w.index_of(c.a)));
    s.contact_b.push_back(static_cast<std::uint32_t>(w.index_of(c.b)));
    s.contact_normal.push_back(c.normal);
    s.contact_shear.push_back(c.shear);
    s.contact_bonded.push_back(c.bonded ? 1 : 0);
  });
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
