#pragma once
// Particle state as a structure of arrays (disks of unit thickness t = 1 m).
//
// Storage order is NOT stable: the world re-sorts particles into cell order at every
// neighbour-list rebuild (memory locality) and compacts them when particles are removed. The
// `id` of a particle never changes; use `World::index_of(id)` to find a particle's current slot.
#include <cstdint>
#include <vector>

#include "cutter_dem/engine/pair_key.hpp"

namespace drillsim::dem {

struct Particles {
  // kinematics (SI): position m, velocity m/s (at the half step), rotation rad, angular velocity rad/s
  std::vector<double> x, y, vx, vy, theta, omega;
  // accumulated force N/m and torque N m/m of the current step
  std::vector<double> fx, fy, torque;
  // external force per particle, N/m (e.g. fluid pressure); set by the scene, kept until changed
  std::vector<double> fext_x, fext_y;
  // properties: radius m, mass kg/m, and inverses (mass and moment of inertia I = m R²/2)
  std::vector<double> radius, mass, inv_mass, inv_inertia;
  std::vector<ParticleId> id;

  std::size_t size() const { return x.size(); }
  /// Appends a disk of radius r and density rho (kg/m³): m = ρ π r² t with t = 1 m.
  void add(ParticleId pid, double px, double py, double r, double rho);
  /// Changes a particle's radius keeping its density (genesis grows and shrinks disks).
  void set_radius(std::size_t k, double r, double rho);
  /// Reorders all arrays: new slot k holds old slot order[k]. Drops slots not listed.
  void permute(const std::vector<std::uint32_t>& order);
};

}  // namespace drillsim::dem
