#include "cutter_dem/engine/particles.hpp"

#include <numbers>

namespace drillsim::dem {

void Particles::add(ParticleId pid, double px, double py, double r, double rho) {
  x.push_back(px); y.push_back(py);
  vx.push_back(0.0); vy.push_back(0.0); theta.push_back(0.0); omega.push_back(0.0);
  fx.push_back(0.0); fy.push_back(0.0); torque.push_back(0.0);
  fext_x.push_back(0.0); fext_y.push_back(0.0);
  radius.push_back(0.0); mass.push_back(0.0); inv_mass.push_back(0.0); inv_inertia.push_back(0.0);
  id.push_back(pid);
  set_radius(size() - 1, r, rho);
}

void Particles::set_radius(std::size_t k, double r, double rho) {
  const double m = rho * std::numbers::pi * r * r;  // t = 1 m
  radius[k] = r;
  mass[k] = m;
  inv_mass[k] = 1.0 / m;
  inv_inertia[k] = 1.0 / (0.5 * m * r * r);
}

namespace {
template <class T>
void apply(std::vector<T>& v, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = v[order[k]];
  v.swap(scratch);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  std::vector<double> s;
  for (auto* v : {&x, &y, &vx, &vy, &theta, &omega, &fx, &fy, &torque, &fext_x, &fext_y, &radius, &mass,
                  &inv_mass, &inv_inertia})
    apply(*v, order, s);
  std::vector<ParticleId> si;
  apply(id, order, si);
}

}  // namespace drillsim::dem
