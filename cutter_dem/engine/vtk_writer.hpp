#pragma once
// ParaView-readable snapshots: legacy VTK polydata (.vtk, ASCII), one vertex per particle with
// point data radius, velocity and id (show with the "Point Gaussian" representation, radius
// scaled by "radius"); crack files hold one vertex per broken bond with mode (1 tensile, 2 shear)
// and time.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "cutter_dem/engine/broken_bond.hpp"

namespace drillsim::dem {

void write_particles_vtk(const std::filesystem::path& file, const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& radius, const std::vector<double>& vx,
                         const std::vector<double>& vy, const std::vector<std::uint32_t>& id);
void write_cracks_vtk(const std::filesystem::path& file, const std::vector<BrokenBond>& cracks, double up_to_time);

}  // namespace drillsim::dem
