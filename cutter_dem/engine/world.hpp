#pragma once
// The DEM world: particles, their contacts and parallel bonds, walls and rigid bodies, advanced by
// `step()`, a sequence of timed stages (see cutter_dem/engine/README.md for the API):
//
//   neighbours  rebuild the cell grid and Verlet lists when something moved more than skin/2
//               (re-sorts particles into cell order, carries contact state over by pair key,
//               removes escaped/removed particles and broken bonds, recomputes Δt)
//   forces      linear contact with friction on every Verlet pair (contact_law.hpp), parallel
//               bonds and their failure (bond_law.hpp) together with the contact of each bonded
//               pair, particle-wall contacts
//   integrate   each particle gathers the forces of its pairs across blocks and of its walls,
//               then local damping + central-difference update; divergence check
//   walls       the step's sums (energies, wall and body forces, cracks), then the walls move:
//               velocity, servo, rigid bodies
//
// Threads: one OpenMP parallel region per step, with one barrier inside (between forces and
// integrate); the rest of a step runs on the calling thread.
// Determinism: pairs inside a block of storage are scattered by the block's owner; pairs across
// blocks and wall contacts are computed into per-pair arrays and gathered per particle through a
// CSR adjacency in ascending order; every sum over particles or pairs is taken over fixed chunks
// added in a fixed order. Results are identical bit for bit for any number of threads.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cutter_dem/engine/bond_interface.hpp"
#include "cutter_dem/engine/bond_law.hpp"
#include "cutter_dem/engine/broken_bond.hpp"
#include "cutter_dem/engine/cell_grid.hpp"
#include "cutter_dem/engine/chunking.hpp"
#include "cutter_dem/engine/contact_batch.hpp"
#include "cutter_dem/engine/energy_account.hpp"
#include "cutter_dem/engine/pair_key.hpp"
#include "cutter_dem/engine/particles.hpp"
#include "cutter_dem/engine/grain_crushing.hpp"
#include "cutter_dem/engine/walls.hpp"

namespace drillsim::dem {

struct WorldSettings {
  double gravity_x = 0.0, gravity_y = 0.0;  // m/s²
  double local_damping = 0.0;               // α of local damping (PFC default 0.7 for quasi-static)
  // β of dashpots in parallel with every intact bond (fraction of critical, on the bond's normal,
  // shear and bending stiffness; bond_law.hpp, bond_dashpot): the bonded rock's own dissipation.
  double bond_damping_ratio = 0.0;
  // Local damping on each grain's velocity and spin relative to the mean of its neighbours' (the
  // grains it touches, and those it was bonded to at the last rebuild) instead of its absolute
  // ones: Galilean invariant (DemNumerics `relative`). Walls are not neighbours.
  bool relative_damping = false;
  double skin = 0.0;                        // Verlet skin, m; 0: 0.25 × the smallest radius
  double fixed_timestep = 0.0;              // s; 0: automatic, Δt = safety × critical
  double timestep_safety = 0.8;             // Δt = safety · min sqrt(m/k)
  bool track_energy = false;                // accumulate the dissipation terms (costs ~10%)
  // Particles leaving this box are removed (counted and reported). Empty box (min >= max): none.
  double domain_min_x = 0, domain_min_y = 0, domain_max_x = 0, domain_max_y = 0;
  // A step moving any particle by more than this fraction of the smallest radius is divergence.
  double divergence_fraction = 0.5;
  // Threads only pay off for large worlds: below this many particles every stage runs on the
  // calling thread (same results: the work is split into the same blocks and chunks either way).
  std::size_t min_parallel_particles = 4096;
};

/// Wall-clock time spent in each stage of `step()`.
struct StageTimes {
  static constexpr int count = 4;
  static constexpr std::array<const char*, count> names = {"neighbours", "forces", "integrate", "walls"};
  std::array<double, count> seconds{};
  // Threaded steps only: each thread's busy seconds in the force and the motion phase ([k][0], [k][1]).
  // The stage's wall time less a thread's busy time is what that thread waited at the barrier (or at
  // the region's end), so the two say how much of a threaded step the imbalance costs.
  std::vector<std::array<double, 2>> thread_busy;
};

class World {
 public:
  explicit World(WorldSettings settings = {});

  // ---- building ---------------------------------------------------------------------------
  void set_contact_model(const ContactModel& m) {
    contact_ = m;
    coefficients_stale_ = true;
  }
  const ContactModel& contact_model() const { return contact_; }
  /// What a bond leaves when it breaks (bond_interface.hpp): by default only its pair's contact.
  void set_bond_interface(const BondInterfaceModel& m) { interface_ = m; }
  const BondInterfaceModel& bond_interface() const { return interface_; }
  /// Broken bonds whose faces still mate (BondState::Interface).
  std::size_t interface_count() const;
  /// Adds a disk (density kg/m³, unit thickness); returns its id (ids are never reused).
  ParticleId add_particle(double x, double y, double radius, double density);
  std::size_t add_wall(const Wall& w);
  std::size_t add_body(const RigidBody& b);
  /// Bonds two particles (by id) with the given properties.
  void add_bond(ParticleId a, ParticleId b, const BondProperties& p);
  /// Room for n bonds (and interfaces) in all, before they are added: the bond arrays at their size, not
  /// grown by doubling (a quarter of slack on a bonded cut's largest arrays: issue 17 item 4).
  void reserve_bonds(std::size_t n);
  /// Joins two particles by faces without a bond (a slit: bond_interface.hpp), with the bond
  /// geometry and stiffness of p; it carries compression, bending and friction, never tension.
  void add_interface(ParticleId a, ParticleId b, const BondProperties& p) {
    add_bond(a, b, p);
    bstate_.back() = BondState::Interface;
  }
  /// Marks a particle for removal at the next rebuild (which is forced).
  void remove_particle(ParticleId id);
  /// Forces a neighbour-list rebuild before the next step (after radii or positions were changed).
  void request_rebuild() { rebuild_requested_ = true; }
  WorldSettings& settings() { return settings_; }

  // ---- running ----------------------------------------------------------------------------
  void step();
  void run(long steps) { for (long s = 0; s < steps; ++s) step(); }

  // ---- state ------------------------------------------------------------------------------
  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  std::vector<Wall>& walls() { return walls_; }
  std::vector<RigidBody>& bodies() { return bodies_; }
  /// Storage index of a particle id (valid until the next rebuild); -1 when removed.
  std::int64_t index_of(ParticleId id) const;
  double time() const { return time_; }
  long step_count() const { return steps_; }
  /// The timestep of the next step, s (valid after the first step or `prepare()`).
  double timestep() const { return dt_; }
  /// min over particles of sqrt(m/k_t), sqrt(I/k_r) (no safety factor), s.
  double critical_timestep() const { return dt_critical_; }
  /// Builds neighbour lists and the timestep now (done by the first step otherwise).
  void prepare();

  std::size_t bond_count() const;  // intact bonds
  struct BondView { ParticleId a, b; BondForces forces; BondProperties props; };
  /// A copy of every intact bond (for_each_intact_bond's order), with its properties: 104 B each.
  std::vector<BondView> bonds() const;
  /// Calls f(a, b, forces, props) for each intact bond (the ids, BondForces and BondProperties by const
  /// reference), in the bond arrays' order — that of bonds() — without copying them: for readers that need
  /// part of each bond, such as a snapshot (its ids and forces) at the cut's memory peak (issue 17 item 4).
  /// f must not change the world.
  template <class F> void for_each_intact_bond(F&& f) const {
    for (std::size_t b = 0; b < bstate_.size(); ++b)
      if (bstate_[b] == BondState::Intact) f(bid_a_[b], bid_b_[b], bforces_[b], bprops_[b]);
  }
  const std::vector<BrokenBond>& broken_bonds() const { return broken_; }
  std::size_t contact_count() const;                  // particle pairs that overlap now
  /// A particle pair that overlaps now (read-only; for outputs): the ids, its normal force
  /// F_n = max(0, k_n·overlap − c_n·v_n) at the current positions and velocities (repulsive,
  /// N/m; what the next step's contact law starts from), its shear spring (N/m, on a along t) and
  /// whether the pair has an intact bond (its bond's forces are in `bonds()`).
  struct ContactView { ParticleId a, b; double normal, shear; bool bonded; };
  /// The contact_count() pairs: Verlet pairs, then bonded (or just broken) pairs, each in storage order.
  std::vector<ContactView> contacts() const;
  /// Calls f for each of contacts()'s pairs, in its order, without the copy (a snapshot's: issue 17 item 4).
  /// f must not change the world.
  void for_each_contact(const std::function<void(const ContactView&)>& f) const;
  /// Checks what must hold after any step and throws SimulationError naming the first violation:
  /// every position, velocity and spin finite; every intact bond's partners present (their ids
  /// map to the storage slots the bond uses); Newton's third law over the step's forces, i.e.
  /// Σ_k F_k (the step's total forces, particles().fx/fy) minus gravity, the external forces and
  /// the walls' contact forces is zero to within 1e-9 of the summed force magnitudes. Valid right
  /// after step() (before external forces are changed). Always compiled; with the CMake option
  /// DRILLSIM_HEAVY_VALIDATION, step() calls it at the end of every step.
  void check_invariants() const;
  std::vector<int> coordination() const;               // contacts + intact bonds per particle (storage order)
  std::size_t removed_count() const { return removed_total_; }
  /// Splits every grain loaded beyond its crushing strength into three fragments (grain_crushing.hpp;
  /// world_crushing.cpp), in ascending id order, and rebuilds at once; the jump in stored energy is
  /// booked as `crushing`. Call between steps. Returns how many grains crushed now.
  std::size_t crush_grains(const GrainCrushing& c);
  std::size_t crushed_count() const { return crushed_total_; }
  const std::vector<ParticleId>& removed_ids() const { return removed_ids_; }
  long rebuild_count() const { return rebuilds_; }
  /// Keys of the near pairs: the Verlet list's (every unbonded pair closer than R_A + R_B + skin
  /// at the last rebuild), then the bonded pairs closer than R_A + R_B + skin now (their contacts
  /// are computed with their bonds, outside the Verlet list). Right after a rebuild these are
  /// exactly the pairs within the cut-off; between rebuilds they include every touching pair.
  std::vector<PairKey> verlet_pair_keys() const;
  std::size_t verlet_pair_count() const;  // verlet_pair_keys().size()
  double skin() const { return skin_; }

  EnergyAccount energy() const;
  const StageTimes& stage_times() const { return times_; }
  /// Bytes held by the world's arrays (capacity), for the memory-per-particle figure.
  std::size_t memory_bytes() const;
  /// A hash of positions, velocities and rotations in id order (bitwise; for determinism tests).
  std::uint64_t state_hash() const;

 private:
  void rebuild();
  void remove_pending_particles();
  void sort_into_cells();
  void order_bonds_by_storage();
  void build_pairs();
  void build_wall_candidates();
  void build_gather_lists();
  void compute_timestep();
  double dashpot_step_factor() const;
  bool is_crushing(ParticleId id) const { return id < crushing_id_.size() && crushing_id_[id] != 0; }
  bool rolls() const;                  // the grains' or a wall's contacts have rolling resistance  // ≤ 1: the stable step's reduction for the world's dashpots
  bool needs_rebuild() const;

  void partition_into_blocks();
  void size_step_buffers();
  void compute_pair_coefficients();
  // One step's work after the rebuild check: phases run by every thread of the team (or by the
  // calling thread alone), then the serial sums.
  void force_phase(const Team& team);
  template <bool kTrack, bool kRoll> void forces_kernel(const Team& team);
  bool corner_belongs_elsewhere(const Wall& w, double s, double px, double py) const;
  void motion_phase(const Team& team);
  template <bool kDamping, bool kTrack> void motion_kernel(const Team& team);
  void build_neighbour_lists();                      // for relative damping, at a rebuild
  void relative_velocity_pass(const Team& team);     // u = v − mean of the neighbours' v
  void finish_step();
  void record_broken_bonds();
  void move_walls();

  WorldSettings settings_;
  ContactModel contact_;
  BondInterfaceModel interface_;
  Particles p_;
  std::vector<Wall> walls_;
  std::vector<RigidBody> bodies_;
  ParticleId next_id_ = 0;
  std::vector<std::int64_t> index_of_id_;

  // Verlet pairs (storage indices, i < j), their keys and contact state, per-pair results.
  // A pair with an intact bond is not in the Verlet list: its contact is computed with its bond
  // (one geometry, one scatter), and stays with the bond entry until the next rebuild even if the
  // bond breaks; then its shear state moves into the Verlet list by pair key.
  std::vector<std::uint32_t> pi_, pj_;
  std::vector<PairKey> pkey_;
  std::vector<double> pshear_;
  std::vector<double> proll_;  // rolling moment (rolling_resistance.hpp); sized only when the model rolls
  std::vector<PairCoefficients> pcoef_;  // per pair: k_n and c_n of the contact model (set at a rebuild)
  bool coefficients_stale_ = true;        // the contact model changed since pcoef_ was filled
  std::vector<std::uint32_t> touch_list_;  // scratch: the touching pairs of each block / chunk, this step
  // Blocks of storage (see world_forces.cpp): particles [block_start_[b], block_start_[b+1]);
  // pairs and bonds with both partners in block b come first, grouped by block; those across
  // blocks follow, from cross_pair_start_ / cross_bond_start_ on.
  std::vector<std::size_t> block_start_{0, 0}, block_pair_start_{0, 0}, block_bond_start_{0, 0};
  std::size_t cross_pair_start_ = 0, cross_bond_start_ = 0;
  // Cross-block pairs: force on i (x, y) and the torques on i and j, per cross pair.
  std::vector<double> pfx_, pfy_, pti_, ptj_;
  // Gather lists: for particle k, entries [gstart_[k], gstart_[k+1]) of gentry_, each
  // (index << 3 | kind) (GatherKind in world_forces.cpp): its cross-block pairs, then its
  // cross-block bonds, then its wall candidates, each group in ascending order.
  std::vector<std::uint32_t> gstart_, gentry_;

  // Bonds (persistent; broken ones are dropped at the next rebuild).
  std::vector<ParticleId> bid_a_, bid_b_;
  std::vector<std::uint32_t> bi_, bj_;
  std::vector<BondProperties> bprops_;
  std::vector<BondForces> bforces_;
  std::vector<BondState> bstate_;
  std::vector<double> bshear_;                // contact shear state of the bonded pair (as pshear_)
  std::vector<double> broll_;                 // its contact's rolling moment (as proll_)
  std::vector<PairCoefficients> bcoef_;       // contact k_n, c_n of the bonded pair (as pcoef_)
  // Cross-block bonds: force on i (x, y) and torques on i and j, contact and bond together.
  std::vector<double> bfx_, bfy_, bti_, btj_;

  // Wall candidates (wall, storage index) with their shear state, and this step's results:
  // force and torque on the particle, whether it touches, k_n, wall work, slip and dashpot energy.
  std::vector<std::uint32_t> wc_wall_, wc_p_;
  std::vector<PairKey> wc_key_;
  std::vector<double> wc_shear_, wc_roll_;
  std::vector<double> wc_fx_, wc_fy_, wc_torque_, wc_kn_, wc_work_, wc_slip_, wc_dash_;
  std::vector<std::uint8_t> wc_touch_;

  // Rebuild bookkeeping.
  CellGrid grid_;
  std::vector<double> wall_ax0_, wall_ay0_;
  double skin_ = 0.0, disp_bound_ = 0.0, r_min_ = 0.0, r_max_ = 0.0;
  bool rebuild_requested_ = true;
  std::vector<ParticleId> pending_removal_;
  std::vector<ParticleId> removed_ids_;
  std::size_t removed_total_ = 0;
  // Crushable grains: the generation of each id (0: an original grain), and the ids leaving the
  // world as crushed (their energy is not "removed": crush_grains books the jump as crushing).
  std::vector<std::uint8_t> generation_of_id_, crushing_id_;
  std::size_t crushed_total_ = 0;
  long rebuilds_ = 0;

  double time_ = 0.0, dt_ = 0.0, dt_critical_ = 0.0;
  long steps_ = 0;
  bool prepared_ = false;
  bool parallel_ = false;  // settings_.min_parallel_particles reached

  std::vector<BrokenBond> broken_;
  mutable EnergyAccount energy_;  // accumulated terms; stored terms filled by energy()
  bool initial_energy_set_ = false;
  StageTimes times_;
  // Partial sums per unit of work (fixed units → thread-count independent), added in unit order.
  // Force phase units: the blocks, then the cross-pair chunks, cross-bond chunks, wall chunks.
  std::vector<double> unit_slip_, unit_dash_;
  std::vector<int> unit_broken_;
  // Motion phase units: chunks of kChunk particles.
  std::vector<double> chunk_damp_, chunk_grav_, chunk_ext_, chunk_v2_;
  // Relative damping (settings_.relative_damping): per particle, its Verlet partners (tested for
  // touch each step) then its bond partners at the rebuild (always neighbours), as a CSR list;
  // and this step's velocity and spin relative to the touching ones' mean.
  std::vector<std::uint32_t> nstart_, npartner_, nbonded_start_;
  std::vector<double> rel_vx_, rel_vy_, rel_w_;
  std::vector<int> chunk_bad_;
  // Bonds that broke this step, per thread: (bond, crack x, crack y) taken before the move.
  struct PendingCrack { std::size_t bond; double x, y; };
  std::vector<std::vector<PendingCrack>> pending_cracks_;
};

}  // namespace drillsim::dem
