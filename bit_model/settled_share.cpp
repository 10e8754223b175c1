#include "bit_model/settled_share.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Dense>

namespace drillsim::bit {

namespace {
// Ring weights a_k: the area of every ring some cutter sweeps.
std::vector<double> ring_weights(const BitModel& m) {
  const auto& g = m.rings();
  std::vector<double> a(g.ring_count, 0.0);
  for (std::size_t k = 0; k < g.ring_count; ++k) a[k] = g.coverage[k] > 0 ? g.area[k] : 0.0;
  return a;
}

double objective_with(const std::vector<double>& a, const std::vector<double>& q) {
  double sa = 0, sq = 0;
  for (std::size_t k = 0; k < q.size(); ++k) {
    sa += a[k];
    sq += a[k] * q[k];
  }
  if (sa <= 0) return 0.0;
  const double mean = sq / sa;
  double phi = 0;
  for (std::size_t k = 0; k < q.size(); ++k) phi += a[k] * (q[k] - mean) * (q[k] - mean);
  return phi;
}
}  // namespace

double ring_spread_objective(const BitModel& model, const std::vector<double>& q) {
  return objective_with(ring_weights(model), q);
}

SettleResult settle_forces(BitModel& model, const OperatingPoint& op, std::vector<double> start, SettleOptions opt) {
  const std::size_t M = model.cutter_count();
  const std::size_t K = model.rings().ring_count;
  const double W = op.wob;
  SettleResult r;
  if (start.empty()) start = model.as_loaded_forces(W);
  r.forces = start;
  if (!(W > 0) || M == 1) {
    r.converged = true;
    return r;
  }
  const std::vector<double> a = ring_weights(model);
  const double sum_a = std::accumulate(a.begin(), a.end(), 0.0);
  const auto& sweeps = model.rings().sweeps;
  const auto& members = model.ring_members();

  std::vector<double> q, q_trial, x = start, y(M);
  std::vector<std::vector<double>> J;
  Eigen::MatrixXd G(M, M);
  Eigen::VectorXd g(M), u(M);
  double mu = 1e-3;  // Levenberg–Marquardt damping, relative to each cutter's own curvature
  model.depth_per_rev(op, x, q, &J);
  double phi = objective_with(a, q);
  r.objective_start = phi;
  const double phi_floor = 1e-24 * std::max(phi, 1e-300);

  for (r.iterations = 0; r.iterations < opt.max_iterations; ++r.iterations) {
    if (phi <= phi_floor) {
      r.converged = true;
      break;
    }
    // ---- linear model: g = Jᵀ A (q − q̄), G = Jᵀ A J − u uᵀ / Σa, u = Jᵀ a --------------------
    double qbar = 0;
    for (std::size_t k = 0; k < K; ++k) qbar += a[k] * q[k];
    qbar /= sum_a;
    G.setZero();
    g.setZero();
    u.setZero();
    for (std::size_t k = 0; k < K; ++k) {
      if (a[k] == 0) continue;
      const auto& mem = members[k];
      for (std::size_t s = 0; s < mem.size(); ++s) {
        const std::size_t ps = sweeps[mem[s].first].cutter;
        const double js = J[mem[s].first][mem[s].second];
        g[ps] += a[k] * (q[k] - qbar) * js;
        u[ps] += a[k] * js;
        for (std::size_t t = 0; t < mem.size(); ++t) {
          const std::size_t pt = sweeps[mem[t].first].cutter;
          G(ps, pt) += a[k] * js * J[mem[t].first][mem[t].second];
        }
      }
    }
    G.noalias() -= u * u.transpose() / sum_a;
    const double diag_max = std::max(G.diagonal().maxCoeff(), 1e-300);

    bool accepted = false;
    while (!accepted) {
      // ---- active-set solve of the quadratic model over Σp = 0, x + p ≥ 0 --------------------
      Eigen::VectorXd p = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(M));
      std::vector<char> free(M);
      for (std::size_t i = 0; i < M; ++i) free[i] = x[i] > 0 ? 1 : 0;
      for (std::size_t inner = 0; inner < 4 * M + 10; ++inner) {
        std::vector<std::size_t> idx;
        for (std::size_t i = 0; i < M; ++i)
          if (free[i]) idx.push_back(i);
        Eigen::VectorXd damp(static_cast<Eigen::Index>(M));
        for (std::size_t i = 0; i < M; ++i) {
          damp[static_cast<Eigen::Index>(i)] = mu * (G(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) + 1e-9 * diag_max);
        }
        const Eigen::VectorXd grad = g + G * p + damp.cwiseProduct(p);
        const auto nW = static_cast<Eigen::Index>(idx.size());
        Eigen::MatrixXd H(nW, nW);
        Eigen::VectorXd rhs(nW);
        for (Eigen::Index i = 0; i < nW; ++i) {
          rhs[i] = -grad[static_cast<Eigen::Index>(idx[static_cast<std::size_t>(i)])];
          for (Eigen::Index j = 0; j < nW; ++j) {
            H(i, j) = G(static_cast<Eigen::Index>(idx[static_cast<std::size_t>(i)]),
                        static_cast<Eigen::Index>(idx[static_cast<std::size_t>(j)]));
          }
          H(i, i) += damp[static_cast<Eigen::Index>(idx[static_cast<std::size_t>(i)])];
        }
        const Eigen::LLT<Eigen::MatrixXd> llt(H);
        const Eigen::VectorXd x1 = llt.solve(rhs);
        const Eigen::VectorXd y1 = llt.solve(Eigen::VectorXd::Ones(nW));
        const double nu = x1.sum() / y1.sum();
        const Eigen::VectorXd s = x1 - nu * y1;
        const double smax = nW > 0 ? s.cwiseAbs().maxCoeff() : 0.0;
        if (smax <= 1e-13 * W) {
          // Stationary on the free set: free the fixed cutter that most wants force, if any.
          std::size_t best = M;
          double best_lambda = -1e-12 * std::abs(nu) - 1e-300;
          for (std::size_t i = 0; i < M; ++i) {
            if (free[i]) continue;
            const double lambda = grad[static_cast<Eigen::Index>(i)] + nu;
            if (lambda < best_lambda) {
              best_lambda = lambda;
              best = i;
            }
          }
          if (best == M) break;
          free[best] = 1;
          continue;
        }
        double alpha = 1.0;
        std::size_t blocking = M;
        for (Eigen::Index i = 0; i < nW; ++i) {
          const std::size_t c = idx[static_cast<std::size_t>(i)];
          if (s[i] < 0) {
            const double room = x[c] + p[static_cast<Eigen::Index>(c)];
            const double ai = room / -s[i];
            if (ai < alpha) {
              alpha = ai;
              blocking = c;
            }
          }
        }
        for (Eigen::Index i = 0; i < nW; ++i) p[static_cast<Eigen::Index>(idx[static_cast<std::size_t>(i)])] += alpha * s[i];
        if (blocking < M) {
          p[static_cast<Eigen::Index>(blocking)] = -x[blocking];
          free[blocking] = 0;
        } else {
          // A full step: the free-set optimum; loop once more to check the multipliers.
        }
      }
      // ---- line search on the true objective -----------------------------------------------
      const double pmax = p.cwiseAbs().maxCoeff();
      if (pmax <= 1e-13 * W) {
        r.converged = true;
        accepted = true;
        break;
      }
      // Levenberg–Marquardt acceptance: a step that lowers Φ is taken and the damping relaxed;
      // otherwise the damping grows (shorter, more gradient-like steps) and the step is redone.
      for (std::size_t i = 0; i < M; ++i) y[i] = std::max(0.0, x[i] + p[static_cast<Eigen::Index>(i)]);
      const double sum = std::accumulate(y.begin(), y.end(), 0.0);
      for (auto& v : y) v *= W / sum;  // keep Σ F = W exactly despite rounding
      model.depth_per_rev(op, y, q_trial, nullptr);
      const double phi_trial = objective_with(a, q_trial);
      if (phi_trial < phi) {
        const double drop = phi - phi_trial;
        x = y;
        phi = phi_trial;
        accepted = true;
        mu = std::max(1e-9, mu * 0.3);
        if (drop <= opt.relative_tolerance * phi_trial) r.converged = true;
      } else {
        mu *= 10.0;
        if (mu > 1e8) {
          r.converged = true;  // no descent at any damping: a (local) optimum
          accepted = true;
        }
      }
    }
    if (r.converged) break;
    model.depth_per_rev(op, x, q, &J);
  }
  r.forces = x;
  r.objective = phi;
  r.cutters_unloaded = static_cast<std::size_t>(std::count(x.begin(), x.end(), 0.0));
  return r;
}

}  // namespace drillsim::bit
