#include "cutter_dem/cutting/cut_run.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <optional>
#include <unordered_set>
#include <utility>

#include <fmt/format.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "core/error.hpp"
#include "core/random.hpp"
#include "core/steady_state.hpp"
#include "cutter_dem/cutting/cut_figures.hpp"
#include "cutter_dem/cutting/cut_energy_ledger.hpp"
#include "cutter_dem/cutting/cut_frame.hpp"
#include "cutter_dem/cutting/cutter_load.hpp"
#include "cutter_dem/cutting/reference_surface.hpp"
#include "cutter_dem/engine/bond_counts.hpp"
#include "cutter_dem/engine/local_damping.hpp"
#include "cutter_dem/genesis/genesis.hpp"
#include "cutter_dem/genesis/bond_specimen.hpp"

namespace drillsim::dem::cutting {

namespace {

/// Sets the OpenMP thread count of the calling thread for the scope of a run, and restores it.
class ThreadScope {
 public:
  explicit ThreadScope(int threads) {
#ifdef _OPENMP
    saved_ = omp_get_max_threads();
    omp_set_num_threads(threads);
#else
    (void)threads;
#endif
  }
  ~ThreadScope() {
#ifdef _OPENMP
    omp_set_num_threads(saved_);
#endif
  }
 private:
  int saved_ = 1;
};

/// Removes the grains that the cutter's outline at `tip` would overlap (a scratch's starting pocket).
void remove_grains_under_cutter(World& w, const CutterGeometry& g, Point tip) {
  const Particles& P = w.particles();
  std::vector<ParticleId> pocket;
  for (std::size_t k = 0; k < P.size(); ++k)
    if (disk_overlaps_cutter(g, tip, P.x[k], P.y[k], P.radius[k])) pocket.push_back(P.id[k]);
  for (ParticleId id : pocket) w.remove_particle(id);
}

CutSnapshot snapshot_of(World& w, const CutterHandle& cutter, const CutterGeometry& g, double t) {
  CutSnapshot s;
  static_cast<ParticleSnapshot&>(s) = ParticleSnapshot::of(w);
  s.time = t;  // of cutting, not the world's clock
  s.cutter = cutter_outline(g, cutter_tip(w, cutter));
  return s;
}

/// The snapshot in the rock's coordinates and velocities (frame moving_rock: x − rock_shift,
/// v_x − rock_vx), so that it reads like one of the moving cutter; unchanged when the cutter moves.
void to_rock_frame(CutSnapshot& s, const CutFrame& f, double v) {
  if (!f.rock_moves()) return;
  for (double& x : s.x) x = f.in_rock(x);
  for (double& vx : s.vx) vx -= f.rock_vx(v);
  for (Point& p : s.cutter) p.x = f.in_rock(p.x);
}

/// One cut as named phases (issue #18 item 1): build the world, place the cutter, settle, then a
/// loop of apply the cutter's load → step → book the step → sample → remove debris → stop?
/// Every phase reads the setup and updates the run's state; nothing else holds state.
class CutRun {
 public:
  /// `disposable`: when given (it is `specimen`), emptied once the world is built from it.
  CutRun(const CutSetup& s, const Specimen& specimen, const CutRunOptions& options, Specimen* disposable = nullptr)
      : s_(s), options_(options), specimen_(specimen), disposable_(disposable), L_(s.specimen.length), D_(s.specimen.depth),
        r_min_(s.material.radius_min), r_max_(r_min_ * s.material.radius_ratio),
        scratch_(s.control == CutControl::Depth), pressurised_(s.bhp.upper_bound() > 0.0),
        clean_rng_(Random::derive(s.material.seed, 0xc1ea)) {}

  CutResult run() {
    res_.memory_at_start = options_.memory_at_start;
    build_world();
    place_cutter();
    try {
      settle();
      cut();
    } catch (const SimulationError& e) {
      if (options_.partial) {
        finish(std::string("failed: ") + e.what());
        *options_.partial = res_;
      }
      throw;
    }
    finish(stop_);
    // Moved, not copied: a copy would hold the series, snapshots and cracks twice beside the world
    // (the run's memory peak; issue 17 item 4). The run is over: nothing reads res_ again.
    return std::move(res_);
  }

 private:
  // ---- phase 1: the world (the bonded specimen, its walls, the domain), released -------------------
  void build_world() {
    res_.specimen_hash = specimen_.recipe_hash;
    WorldSettings ws;
    s_.numerics.apply(ws);
    ws.track_energy = true;
    w_ = make_bonded_world(specimen_, s_.material, ws);
    if (disposable_) *disposable_ = Specimen{};  // the world holds what the run needs of it
    {  // dashpots (damping: dashpots) on every contact: grains here, walls and cutter below
      ContactModel grains = w_.contact_model();
      s_.numerics.apply(grains);
      w_.set_contact_model(grains);
    }
    res_.particles = w_.particles().size();
    res_.bonds_initial = w_.bond_count();

    // Walls: left, right, bottom (fixed, smooth), tall enough to keep the debris in.
    wall_top_ = D_ + 2.0 * outline_height(s_.cutter) + 0.02;
    frame_ = CutFrame{s_.frame, {w_.walls().size(), w_.walls().size() + 1, w_.walls().size() + 2}, 0.0};
    Wall wall;
    wall.model.modulus = s_.wall_modulus;
    wall.model.stiffness_ratio = s_.material.contact_stiffness_ratio;
    wall.model.friction = 0.0;
    s_.numerics.apply(wall.model);
    wall.ax = -r_max_; wall.ay = 0.0; wall.bx = L_ + r_max_; wall.by = 0.0;
    w_.add_wall(wall);
    const bool servo = s_.confining_stress > 0.0;
    for (int side = 0; side < 2; ++side) {
      Wall lw = wall;
      const double x = side == 0 ? 0.0 : L_;
      lw.ax = x; lw.ay = -r_max_; lw.bx = x; lw.by = wall_top_;
      if (servo) {
        lw.motion = WallMotion::Servo;
        lw.servo_stress = s_.confining_stress;
        lw.dir_x = side == 0 ? 1.0 : -1.0;
        lw.loaded_length = D_;
        lw.servo_max_speed = 0.05;
      }
      w_.add_wall(lw);
    }
    const double margin = 0.05;
    // A moving rock travels left by up to the run's length of cut: the domain reaches that far.
    const double travel = frame_.rock_moves()
                              ? max_rock_travel(s_.stop.duration, s_.speed.upper_bound(), s_.stop.cut_length, L_)
                              : 0.0;
    w_.settings().domain_min_x = -margin - travel;
    w_.settings().domain_max_x = L_ + margin;
    w_.settings().domain_min_y = -margin;
    w_.settings().domain_max_y = wall_top_ + margin;
    res_.box_x0 = 0.0; res_.box_x1 = L_; res_.box_y0 = 0.0;

    // Release: the genesis box becomes the walls, the top is free; the locked-in stress relaxes.
    w_.run(s_.specimen.release_steps);
    // The depth's reference: where the lowered cutter first touches the intact surface, along x.
    reference_ = ReferenceSurface(w_.particles(), s_.cutter, 0.0, L_, 0.25 * r_min_);
    surface_ = reference_.mean();
    res_.surface_y_m = surface_;
    res_.reference_x0_m = reference_.x0();
    res_.reference_spacing_m = reference_.spacing();
    res_.reference_y_m = reference_.heights();
  }

  // ---- phase 2: the cutter -------------------------------------------------------------------------
  // Force control: the cutter is lowered onto the grains near the left end (a small gap left).
  // Depth control (a scratch): its tip is held at the depth of cut below the mean surface, in a
  // pocket cut to its outline (the grains it would overlap are removed), as a scratch starts.
  void place_cutter() {
    tip_x0_ = s_.start_offset;
    reach_ = cutter_front_reach(s_.cutter);
    const double tip_y = scratch_ ? surface_ - s_.depth_of_cut : reference_.at(tip_x0_) + 0.02 * r_min_;
    if (scratch_) remove_grains_under_cutter(w_, s_.cutter, {tip_x0_, tip_y});
    cutter_ = add_cutter(w_, s_.cutter, {tip_x0_, tip_y});
    if (scratch_) w_.bodies()[cutter_.body].dynamic_y = false;  // held: its vertical speed stays 0
    // A grain rolls on the cutter's face as on another grain (its shape): the material's μ_r.
    for (std::size_t wall_index : cutter_.walls) {
      w_.walls()[wall_index].model.rolling_friction = s_.material.rolling_friction;
      s_.numerics.apply(w_.walls()[wall_index].model);
    }
    w_.prepare();
    ledger_.emplace(w_.energy());
    cracks0_ = w_.broken_bonds().size();
    res_.snapshots.reserve(s_.snapshot_times.size());
    snap_times_ = s_.snapshot_times;
    std::sort(snap_times_.begin(), snap_times_.end());
  }

  // ---- phase 3: settle: F and P ramped up, the cutter damped, no horizontal motion -----------------
  void settle() {
    wall0_ = std::chrono::steady_clock::now();
    const double t_settle0 = w_.time();
    while (w_.time() - t_settle0 < s_.settle_time) {
      const double tau = w_.time() - t_settle0;
      const double ramp = std::min(1.0, tau / s_.ramp_time);
      step_once(ramp * s_.force(0.0), ramp * s_.bhp(0.0), 0.0, CutterPhase::settling);
      if (steps_ % 64 == 0) check_bounds(tau - s_.settle_time);
    }
  }

  // ---- phase 4: cut: the loop -----------------------------------------------------------------------
  void cut() {
    const double kick = start_frame(w_, frame_, s_.speed(0.0));
    if (frame_.rock_moves()) ledger_->add_frame_kick(kick);
    crack_shift_.resize(w_.broken_bonds().size() - cracks0_, 0.0);  // the settle's cracks: the rock had not moved
    t0_ = w_.time();
    res_.cut_start_world_time_s = t0_;
    prev_depth_ = depth_of(cutter_tip(w_, cutter_));
    work_h_ = work_v_ = 0.0;  // ME counts from the start of the cut
    // A run to a duration knows its samples (t = 0, one per interval, and the end): the columns are sized
    // once rather than doubled (up to twice the memory, and a copy at each doubling).
    if (s_.stop.duration > 0) res_.series.reserve(static_cast<std::size_t>(s_.stop.duration / s_.output_interval) + 3);
    sample(0.0);
    next_sample_ = s_.output_interval;
    long last_progress = 0;
    for (;;) {
      take_snapshot_if_due();
      if (s_.stop.duration > 0 && t_ >= s_.stop.duration - 1e-12) { stop_ = "duration"; break; }
      if (s_.stop.cut_length > 0 && distance_ >= s_.stop.cut_length) { stop_ = "cut_length"; break; }
      const double v = s_.speed(t_);
      if (s_.depth_varies()) follow_depth_profile(t_ + w_.timestep());
      step_once(s_.force(t_), s_.bhp(t_), v, CutterPhase::cutting);
      book_step(v);
      if (t_ >= next_sample_ - 1e-12) {
        sample(t_);
        next_sample_ += s_.output_interval;
        if (steady_enough()) { stop_ = "stderr_tolerance"; break; }
      }
      if (steps_ % 64 == 0) check_bounds(t_);
      crush_grains();
      remove_debris();
      if (options_.progress && steps_ - last_progress >= 2000) {
        last_progress = steps_;
        report_progress();
      }
    }
    if (res_.series.time_s.back() < t_ - 1e-12) sample(t_);
  }

  /// A scratch of varying depth: the held cutter's vertical speed set so that its tip is at d(t_next)
  /// below the mean surface after this step (the gap closed each step, so no drift accumulates).
  void follow_depth_profile(double t_next) {
    RigidBody& body = w_.bodies()[cutter_.body];
    const double target_y = surface_ - s_.depth_profile(t_next);
    body.vy = (target_y - cutter_tip(w_, cutter_).y) / w_.timestep();
  }

  // ---- the step: apply the cutter's load, step the world, check the cutter -------------------------
  void step_once(double force, double pressure, double vx, CutterPhase phase) {
    if (steps_ % s_.pressure_update_steps == 0) update_pressure(pressure);
    RigidBody* body = &w_.bodies()[cutter_.body];
    if (scratch_) {  // held at its depth: no load, no settling
      force = 0.0;
      phase = CutterPhase::cutting;
    }
    const double vertical_damping = phase == CutterPhase::cutting ? s_.vertical_damping : 0.0;
    body->applied_fx = pc_x_;
    body->applied_fy = cutter_vertical_load(force, pc_y_, body->force_y, body->vy, phase, s_.settle_damping,
                                            vertical_damping);
    set_cutter_horizontal_velocity(w_, cutter_, frame_.cutter_vx(vx));
    drive_rock_walls(w_, frame_, vx);
    // The horizontal work is booked at the relative speed vx, F_h · V: in moving_rock the cutter
    // itself does none (the rock's walls do, in the energy account's wall_work), and ME and mse
    // stay the cut's work in either frame.
    const double vwx = vx, vwy = body->vy;
    particle_steps_ += static_cast<double>(w_.particles().size());
    w_.step();
    ++steps_;
    body = &w_.bodies()[cutter_.body];
    const double dt = w_.timestep();
    work_h_ += -body->force_x * vwx * dt;
    work_v_ += -body->force_y * vwy * dt;
    if (!std::isfinite(body->vy) || std::fabs(body->vy) > 1e3)
      throw SimulationError(fmt::format("the cutter's motion diverged at step {}, t = {:.6g} s (vertical speed {:.3g} "
                                        "m/s); likely cause: a cutter mass too small for its contact stiffness",
                                        w_.step_count(), w_.time(), body->vy));
  }

  /// The fluid pressure on the grains' exposed surface and on the cutter's outline.
  void update_pressure(double p) {
    if (!pressurised_) return;
    const auto outline = cutter_outline(s_.cutter, cutter_tip(w_, cutter_));
    CutterSurface surf;
    surf.outline.assign(outline.begin(), outline.end());
    // The closed outline (every edge may be wetted): the cutter and the bit body it sits in are
    // immersed, so the fluid's net push comes only from where rock covers the outline (zero when
    // the cutter is clear of the rock; into the rock where it bears on it). docs/cutting.md.
    // Debris (grains with no intact bond) does not seal the cutter's outline where it touches it.
    const std::vector<int> intact = intact_bonds_per_particle(w_);
    std::vector<std::uint8_t> loose(intact.size());
    for (std::size_t k = 0; k < intact.size(); ++k) loose[k] = intact[k] == 0;
    const FluidBox fluid{frame_.rock_shift, L_ + frame_.rock_shift, 0.0, wall_top_};  // the walls, with the rock
    const PressureForces pf =
        compute_pressure_forces(w_.particles(), fluid, p, r_min_, s_.pressure_method, &surf, &loose);
    Particles& P = w_.particles();
    P.fext_x = pf.fx;
    P.fext_y = pf.fy;
    pc_x_ = pf.cutter_fx;
    pc_y_ = pf.cutter_fy;
  }

  /// Time, distance, the rock's shift, the depth's integral and the forces' averages after a step.
  void book_step(double v) {
    const double dt = w_.timestep();
    t_ = w_.time() - t0_;
    distance_ += v * dt;
    frame_.advance(v, dt);
    if (frame_.rock_moves()) crack_shift_.resize(w_.broken_bonds().size() - cracks0_, frame_.rock_shift);
    const double depth = depth_of(cutter_tip(w_, cutter_));
    depth_integral_ += 0.5 * (depth + prev_depth_) * dt;
    prev_depth_ = depth;
    fh_acc_ += -w_.bodies()[cutter_.body].force_x * dt;
    fv_acc_ += w_.bodies()[cutter_.body].force_y * dt;
    acc_time_ += dt;
  }

  // ---- sample, snapshot, stop ------------------------------------------------------------------------
  /// The reference is fixed to the rock: C = reference(x_tip − rock_shift) − y_tip.
  double depth_of(Point tip) const { return reference_.at(frame_.in_rock(tip.x)) - tip.y; }

  void sample(double tt) {
    CutSeries& S = res_.series;
    const Point tip = cutter_tip(w_, cutter_);
    const double depth = depth_of(tip);
    S.time_s.push_back(tt);
    S.tip_x_m.push_back(frame_.in_rock(tip.x));  // in the rock's coordinates
    S.tip_y_m.push_back(tip.y);
    S.depth_m.push_back(depth);
    S.running_mean_depth_m.push_back(tt > 0 ? depth_integral_ / tt : depth);
    const double avg_h = acc_time_ > 0 ? fh_acc_ / acc_time_ : -w_.bodies()[cutter_.body].force_x;
    const double avg_v = acc_time_ > 0 ? fv_acc_ / acc_time_ : w_.bodies()[cutter_.body].force_y;
    S.force_horizontal_N_per_m.push_back(avg_h);
    S.force_vertical_N_per_m.push_back(avg_v);
    fh_acc_ = fv_acc_ = acc_time_ = 0.0;
    S.applied_force_N_per_m.push_back(s_.force(tt));
    S.speed_m_per_s.push_back(s_.speed(tt));
    S.pressure_Pa.push_back(s_.bhp(tt));
    S.pressure_force_on_cutter_y_N_per_m.push_back(pc_y_);
    S.work_horizontal_J_per_m.push_back(work_h_);
    S.work_vertical_J_per_m.push_back(work_v_);
    double tens = 0, shear = 0;
    for (std::size_t c = cracks0_; c < w_.broken_bonds().size(); ++c)
      (w_.broken_bonds()[c].mode == BondFailure::Tensile ? tens : shear) += 1.0;
    S.cracks_tensile.push_back(tens);
    S.cracks_shear.push_back(shear);
    S.bonds_left.push_back(static_cast<double>(w_.bond_count()));
    S.particles_removed.push_back(static_cast<double>(w_.removed_count()));
    S.grains_crushed.push_back(static_cast<double>(w_.crushed_count()));
    ledger_->append(S, w_.energy());
  }

  void take_snapshot_if_due() {
    if (next_snap_ < snap_times_.size() && t_ >= snap_times_[next_snap_] - 1e-12) {
      res_.snapshots.push_back(snapshot_of(w_, cutter_, s_.cutter, t_));
      to_rock_frame(res_.snapshots.back(), frame_, s_.speed(t_));
      ++next_snap_;
    }
  }

  /// The series the stop rule watches: the depth under force control, F_h in a scratch (its depth is held).
  const std::vector<double>& stop_rule_series() const {
    return scratch_ ? res_.series.force_horizontal_N_per_m : res_.series.depth_m;
  }

  /// The steady mean's standard error / mean of the watched series (NaN when it cannot be told yet).
  double relative_stderr() const {
    const SteadyStateEstimate est = steady_state(stop_rule_series());
    if (est.batches < 10 || !(est.mean > 0)) return std::numeric_limits<double>::quiet_NaN();
    return est.stderr_ / est.mean;
  }

  /// The stop rule on the steady mean's standard error (stop.stderr_tolerance), checked every 50 samples
  /// from stop.min_duration on.
  bool steady_enough() const {
    const CutSeries& S = res_.series;
    if (!(s_.stop.stderr_tolerance > 0 && t_ >= s_.stop.min_duration && S.size() % 50 == 0)) return false;
    return relative_stderr() < s_.stop.stderr_tolerance;  // false for NaN
  }

  void check_bounds(double t) const {
    const Point tip = cutter_tip(w_, cutter_);
    if (tip.y < 2.0 * r_max_)
      throw SimulationError(fmt::format(
          "the cutter reached the bottom of the specimen at t = {:.4g} s{}: its tip is {:.3g} m below the original "
          "surface of a {:.3g} m deep specimen. The force ({:.3g} N/m) is too large for this rock, or the specimen too "
          "shallow (specimen.depth)",
          t, t < 0 ? " (before the cut, as the force was ramped on: t < 0 is the settle phase)" : "", depth_of(tip), D_,
          s_.force(std::max(0.0, t))));
    if (frame_.in_rock(tip.x) + reach_ > L_ - 2.0 * r_max_)
      throw SimulationError(fmt::format(
          "the cutter reached the end of the specimen at t = {:.4g} s after cutting {:.3g} m; shorten the run "
          "(stop.duration, stop.cut_length), or lengthen the specimen (specimen.length)",
          t, frame_.in_rock(tip.x) - tip_x0_));
  }

  // ---- crushable grains (engine/grain_crushing.hpp), every check_interval_steps while cutting ----
  void crush_grains() {
    const GrainCrushing& c = s_.material.crushing;
    if (c.enabled() && steps_ % c.check_interval_steps == 0) w_.crush_grains(c);
  }

  // ---- debris: the debris rule and the cleaning of the groove, every 1000 steps ----------------------
  void remove_debris() {
    if (s_.debris != DebrisRule::keep && steps_ % debris_interval_steps == 0) {
      const Point tip = cutter_tip(w_, cutter_);
      const Particles& P = w_.particles();
      std::vector<ParticleId> gone;
      for (std::size_t k : debris_to_remove(s_.debris, P, intact_bonds_per_particle(w_), {tip, face_height(s_.cutter), surface_, s_.side_flow.cap_height()}))
        gone.push_back(P.id[k]);
      for (ParticleId id : gone) w_.remove_particle(id);
    }
    if (s_.cleaning_fraction > 0 && steps_ % 1000 == 0) {
      const std::vector<int> bonded = intact_bonds_per_particle(w_);
      const Point tip = cutter_tip(w_, cutter_);
      const double behind = tip.x - s_.cutter.length - 2.0 * r_max_;
      const Particles& P = w_.particles();
      for (std::size_t k = 0; k < P.size(); ++k) {
        if (bonded[k] || P.x[k] > behind || P.y[k] < tip.y - 2.0 * r_max_) continue;
        if (!cleaning_decided_.insert(P.id[k]).second) continue;
        // Decided once per particle, in storage order (deterministic: the order is a function of the state).
        if (clean_rng_.uniform() < s_.cleaning_fraction) w_.remove_particle(P.id[k]);
      }
    }
  }

  void report_progress() {
    const double frac = s_.stop.duration > 0 ? t_ / s_.stop.duration : distance_ / s_.stop.cut_length;
    options_.progress(std::min(1.0, frac),
                      scratch_ ? fmt::format("F_h {:.3g} MN/m", -1e-6 * w_.bodies()[cutter_.body].force_x)
                               : fmt::format("depth {:.2f} mm", 1e3 * depth_of(cutter_tip(w_, cutter_))));
  }

  // ---- the result ------------------------------------------------------------------------------------
  void finish(const std::string& why) {
    const CutSeries& S = res_.series;
    res_.loop_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
    res_.steps = steps_;
    res_.particle_steps_per_second = res_.loop_seconds > 0 ? particle_steps_ / res_.loop_seconds : 0.0;
    res_.timestep_s = w_.timestep();
    res_.critical_timestep_s = w_.critical_timestep();
    res_.world_arrays_bytes = w_.memory_bytes();
    res_.cracks.assign(w_.broken_bonds().begin() + static_cast<long>(cracks0_), w_.broken_bonds().end());
    if (frame_.rock_moves())  // where each crack formed, in the rock's coordinates
      for (std::size_t k = 0; k < res_.cracks.size() && k < crack_shift_.size(); ++k)
        res_.cracks[k].x -= crack_shift_[k];
    res_.stop_reason = why;
    if (s_.stop.stderr_tolerance > 0 && !S.time_s.empty()) {
      res_.stop_rule_active = true;
      res_.stop_rule_figure = scratch_ ? "horizontal force" : "depth";
      res_.stop_relative_stderr = relative_stderr();
      res_.stop_tolerance_met = why == "stderr_tolerance";
    }
    if (!S.time_s.empty()) {
      res_.figures = compute_cut_figures(S, distance_, scratch_ ? s_.nominal_depth_of_cut() : 0.0);
      res_.energy_total_input_J_per_m = S.energy_input_J_per_m.back();
      res_.energy_total_residual_J_per_m = S.energy_residual_J_per_m.back();
    }
  }

  // ---- the run's state -------------------------------------------------------------------------------
  const CutSetup& s_;
  const CutRunOptions& options_;
  const Specimen& specimen_;
  Specimen* disposable_;
  const double L_, D_, r_min_, r_max_;
  const bool scratch_, pressurised_;
  CutResult res_;
  World w_;
  CutFrame frame_;
  double wall_top_ = 0.0;
  ReferenceSurface reference_;
  double surface_ = 0.0;
  CutterHandle cutter_;
  double tip_x0_ = 0.0, reach_ = 0.0;
  std::optional<CutEnergyLedger> ledger_;  // from the cutter's placing on
  std::size_t cracks0_ = 0;
  std::vector<double> snap_times_;
  std::size_t next_snap_ = 0;
  double pc_x_ = 0.0, pc_y_ = 0.0;  // pressure force on the cutter, N/m
  double work_h_ = 0.0, work_v_ = 0.0, particle_steps_ = 0.0;
  long steps_ = 0;
  std::chrono::steady_clock::time_point wall0_;
  double depth_integral_ = 0.0, fh_acc_ = 0.0, fv_acc_ = 0.0, acc_time_ = 0.0, next_sample_ = 0.0;
  double t_ = 0.0, distance_ = 0.0, t0_ = 0.0, prev_depth_ = 0.0;
  std::vector<double> crack_shift_;  // moving rock: the rock's shift when each crack (from cracks0 on) formed, m
  std::string stop_ = "duration";
  std::unordered_set<ParticleId> cleaning_decided_;
  Random clean_rng_;
};

}  // namespace

GenesisRecipe specimen_recipe(const CutSetup& s) {
  return GenesisRecipe::of(s.material, s.specimen.length, s.specimen.depth, s.specimen.isotropic_stress);
}

CutResult run_cut(const CutSetup& s, const CutRunOptions& options) {
  s.validate();
  CutRunOptions o = options;
  if (!o.memory_at_start.taken()) o.memory_at_start = MemoryMark::now();  // before the specimen
  bool reused = false;
  CutResult r = run_cut(s, cached_specimen(specimen_recipe(s), &reused), o);
  r.specimen_reused = reused;
  return r;
}

namespace {
CutResult run_cut_on(const CutSetup& s, const Specimen& specimen, const CutRunOptions& options, Specimen* disposable) {
  s.validate();
  if (std::fabs(specimen.width - s.specimen.length) > 1e-9 || std::fabs(specimen.height - s.specimen.depth) > 1e-9)
    throw InputError(fmt::format("cut: the specimen is {:g} x {:g} m, the setup asks for {:g} x {:g} m", specimen.width,
                                 specimen.height, s.specimen.length, s.specimen.depth));
  ThreadScope threads(s.threads);
  if (!options.memory_at_start.taken()) {
    CutRunOptions o = options;
    o.memory_at_start = MemoryMark::now();
    return CutRun(s, specimen, o, disposable).run();
  }
  return CutRun(s, specimen, options, disposable).run();
}
}  // namespace

CutResult run_cut(const CutSetup& s, const Specimen& specimen, const CutRunOptions& options) {
  return run_cut_on(s, specimen, options, nullptr);
}

CutResult run_cut(const CutSetup& s, Specimen&& specimen, const CutRunOptions& options) {
  return run_cut_on(s, specimen, options, &specimen);
}

}  // namespace drillsim::dem::cutting
