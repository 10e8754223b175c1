#include "cutter_dem/benchmark/standard_2d.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include <zlib.h>

#include "core/error.hpp"

namespace drillsim::dem {

std::vector<Disk> read_disks(const std::filesystem::path& file) {
  gzFile f = gzopen(file.c_str(), "rb");  // reads plain text too
  if (!f) throw InputError(file.string() + ": cannot open the packing file");
  std::string text;
  char buf[1 << 16];
  int got;
  while ((got = gzread(f, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(got));
  gzclose(f);
  std::vector<Disk> disks;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    Disk d{};
    if (!(ls >> d.x >> d.y >> d.r) || !(d.r > 0))
      throw InputError(file.string() + ":" + std::to_string(lineno) + ": expected 'x y r' with r > 0");
    disks.push_back(d);
  }
  if (disks.empty()) throw InputError(file.string() + ": no disks");
  return disks;
}

World make_standard_2d_world(const std::vector<Disk>& disks, const Standard2dParameters& p) {
  double r_min = disks[0].r;
  for (const Disk& d : disks) r_min = std::min(r_min, d.r);
  const double m_min = p.density * std::numbers::pi * r_min * r_min;
  const double ln_e = std::log(p.restitution);
  const double zeta = -ln_e / std::sqrt(std::numbers::pi * std::numbers::pi + ln_e * ln_e);
  ContactModel contact;
  contact.kn = p.kn;
  contact.stiffness_ratio = p.stiffness_ratio;
  contact.friction = p.friction;
  contact.normal_gamma = 2.0 * zeta * std::sqrt(2.0 * p.kn / m_min);  // LAMMPS: γ_n for meff = m_min/2

  WorldSettings s;
  s.gravity_y = -p.gravity;
  s.fixed_timestep = p.timestep_factor * std::sqrt(m_min / p.kn);
  s.skin = p.skin;
  World w(s);
  w.set_contact_model(contact);
  for (const Disk& d : disks) w.add_particle(d.x, d.y, d.r, p.density);
  double top = 0.0;
  for (const Disk& d : disks) top = std::max(top, d.y + d.r);
  Wall wall;
  wall.model = contact;
  auto add = [&](double ax, double ay, double bx, double by) {
    wall.ax = ax; wall.ay = ay; wall.bx = bx; wall.by = by;
    w.add_wall(wall);
  };
  const double h = 2.0 * top + 0.1;
  add(0.0, 0.0, p.box_width, 0.0);       // floor
  add(0.0, 0.0, 0.0, h);                 // left
  add(p.box_width, 0.0, p.box_width, h); // right
  return w;
}

}  // namespace drillsim::dem
