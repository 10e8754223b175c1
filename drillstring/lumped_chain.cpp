#include "drillstring/lumped_chain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

namespace drillsim::drillstring {

double LumpedChain::total_buoyed_weight() const {
  double w = 0.0;
  for (double x : buoyed_weight) w += x;
  return w;
}

double LumpedChain::total_mass() const {
  double m = 0.0;
  for (double x : mass) m += x;
  return m;
}

LumpedChain build_chain(const StringDefinition& def, double element_factor) {
  LumpedChain c;
  // The bit is a rigid body at the bottom node: a short, thick element would add a torsional and
  // an axial mode of several kHz that nothing needs and that would set CVODE's step.
  int n_el = 0;
  std::vector<int> per_section;
  for (const auto& s : def.sections) {
    int ne = 0;
    if (s.kind == SectionKind::Vard) ne = 1;
    else if (s.kind != SectionKind::Bit) ne = std::max(1, static_cast<int>(std::lround(s.elements * element_factor)));
    per_section.push_back(ne);
    n_el += ne;
  }
  const int n_nodes = n_el + 1;
  c.mass.assign(n_nodes, 0.0);
  c.inertia.assign(n_nodes, 0.0);
  c.buoyed_weight.assign(n_nodes, 0.0);
  c.mud_axial.assign(n_nodes, 0.0);
  c.mud_torsional.assign(n_nodes, 0.0);
  c.depth.assign(n_nodes, 0.0);
  int e = 0;
  double z = 0.0;
  for (std::size_t si = 0; si < def.sections.size(); ++si) {
    const Section& s = def.sections[si];
    const double A = s.area(), Jp = s.polar_moment();
    const double buoyancy = 1.0 - def.mud_density / s.density;
    if (s.kind == SectionKind::Bit) {  // rigid: all of it on the bottom node
      const double m = s.density * A * s.length;
      c.mass[e] += m;
      c.inertia[e] += s.density * Jp * s.length;
      c.buoyed_weight[e] += m * def.gravity * buoyancy;
      c.mud_axial[e] += s.length * def.damping.mud_axial;
      c.mud_torsional[e] += s.length * def.damping.mud_torsional;
      z += s.length;
      c.depth[e] = z;
    }
    const double Le = per_section[si] > 0 ? s.length / per_section[si] : 0.0;
    for (int k = 0; k < per_section[si]; ++k, ++e) {
      const double ka = (s.kind == SectionKind::Vard && s.spring_stiffness > 0.0) ? s.spring_stiffness
                                                                                  : s.young_modulus * A / Le;
      const double kt = s.shear_modulus * Jp / Le;
      c.k_axial.push_back(ka);
      c.k_torsional.push_back(kt);
      c.c_axial.push_back(def.damping.axial_time_constant * ka);
      c.c_torsional.push_back(def.damping.torsional_time_constant * kt);
      c.element_section.push_back(static_cast<int>(si));
      if (s.kind == SectionKind::Vard) c.vard_element = e;
      const double m = s.density * A * Le, J = s.density * Jp * Le;
      for (int end : {e, e + 1}) {
        c.mass[end] += 0.5 * m;
        c.inertia[end] += 0.5 * J;
        c.buoyed_weight[end] += 0.5 * m * def.gravity * buoyancy;
        c.mud_axial[end] += 0.5 * Le * def.damping.mud_axial;
        c.mud_torsional[end] += 0.5 * Le * def.damping.mud_torsional;
      }
      z += Le;
      c.depth[e + 1] = z;
    }
    if (s.extra_mass > 0.0) {  // at the section's bottom node
      c.mass[e] += s.extra_mass;
      c.buoyed_weight[e] += s.extra_mass * def.gravity * buoyancy;
      // a compact mass of the section's diameter: J = m r^2 / 2
      c.inertia[e] += 0.5 * s.extra_mass * 0.25 * s.outer_diameter * s.outer_diameter;
    }
  }
  return c;
}

std::vector<double> natural_frequencies(const LumpedChain& c, Motion motion, double top_stiffness,
                                        double bottom_stiffness, int how_many) {
  const bool fixed_top = std::isinf(top_stiffness);
  const int n = c.nodes();
  const int first = fixed_top ? 1 : 0;
  const int dof = n - first;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(dof, dof), M = Eigen::MatrixXd::Zero(dof, dof);
  const auto& k = motion == Motion::Axial ? c.k_axial : c.k_torsional;
  const auto& m = motion == Motion::Axial ? c.mass : c.inertia;
  auto add = [&](int i, int j, double v) {
    if (i >= first && j >= first) K(i - first, j - first) += v;
  };
  for (int e = 0; e < c.elements(); ++e) {
    add(e, e, k[e]);
    add(e + 1, e + 1, k[e]);
    add(e, e + 1, -k[e]);
    add(e + 1, e, -k[e]);
  }
  if (!fixed_top) add(0, 0, top_stiffness);
  add(n - 1, n - 1, bottom_stiffness);
  for (int j = first; j < n; ++j) M(j - first, j - first) = m[j];
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, Eigen::EigenvaluesOnly);
  std::vector<double> f;
  for (int i = 0; i < dof && static_cast<int>(f.size()) < how_many; ++i) {
    const double w2 = es.eigenvalues()(i);
    if (w2 > 1e-9 * es.eigenvalues().cwiseAbs().maxCoeff()) f.push_back(std::sqrt(w2) / (2.0 * std::numbers::pi));
  }
  return f;
}

}  // namespace drillsim::drillstring
