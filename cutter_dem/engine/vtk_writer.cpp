#include "cutter_dem/engine/vtk_writer.hpp"

#include <fmt/format.h>

#include "core/atomic_file.hpp"

namespace drillsim::dem {

namespace {
std::string header(std::size_t n, const char* title) {
  std::string s = fmt::format("# vtk DataFile Version 3.0\n{}\nASCII\nDATASET POLYDATA\nPOINTS {} double\n", title, n);
  return s;
}
std::string vertices(std::size_t n) {
  std::string s = fmt::format("VERTICES {} {}\n", n, 2 * n);
  for (std::size_t k = 0; k < n; ++k) s += fmt::format("1 {}\n", k);
  return s;
}
}  // namespace

void write_particles_vtk(const std::filesystem::path& file, const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& radius, const std::vector<double>& vx,
                         const std::vector<double>& vy, const std::vector<std::uint32_t>& id) {
  const std::size_t n = x.size();
  std::string s = header(n, "drillsim DEM particles");
  for (std::size_t k = 0; k < n; ++k) s += fmt::format("{:.9g} {:.9g} 0\n", x[k], y[k]);
  s += vertices(n);
  s += fmt::format("POINT_DATA {}\nSCALARS radius double 1\nLOOKUP_TABLE default\n", n);
  for (double r : radius) s += fmt::format("{:.9g}\n", r);
  s += "SCALARS id int 1\nLOOKUP_TABLE default\n";
  for (auto i : id) s += fmt::format("{}\n", i);
  s += "VECTORS velocity double\n";
  for (std::size_t k = 0; k < n; ++k) s += fmt::format("{:.6g} {:.6g} 0\n", vx[k], vy[k]);
  write_text_atomically(file, s);
}

void write_cracks_vtk(const std::filesystem::path& file, const std::vector<BrokenBond>& cracks, double up_to_time) {
  std::vector<const BrokenBond*> c;
  for (const auto& b : cracks)
    if (b.time <= up_to_time) c.push_back(&b);
  std::string s = header(c.size(), "drillsim DEM cracks (broken bonds)");
  for (const auto* b : c) s += fmt::format("{:.9g} {:.9g} 0\n", b->x, b->y);
  s += vertices(c.size());
  s += fmt::format("POINT_DATA {}\nSCALARS mode int 1\nLOOKUP_TABLE default\n", c.size());
  for (const auto* b : c) s += fmt::format("{}\n", b->mode == BondFailure::Tensile ? 1 : 2);
  s += "SCALARS time double 1\nLOOKUP_TABLE default\n";
  for (const auto* b : c) s += fmt::format("{:.9g}\n", b->time);
  write_text_atomically(file, s);
}

}  // namespace drillsim::dem
