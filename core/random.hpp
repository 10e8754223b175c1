#pragma once
// A portable random stream. std::normal_distribution and friends differ between standard
// libraries, so seeded results would differ between machines; this generator (xoshiro256**,
// seeded through splitmix64) and its transforms are fully specified here, so a seed gives the same
// numbers everywhere.
#include <cstdint>

namespace drillsim {

class Random {
 public:
  explicit Random(std::uint64_t seed);
  std::uint64_t next_u64();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Standard normal (Box–Muller, one value per call; the pair's second value is kept).
  double normal();
  double normal(double mean, double sd) { return mean + sd * normal(); }
  /// A derived, independent stream (for per-case or per-thread seeding).
  static std::uint64_t derive(std::uint64_t seed, std::uint64_t stream);

 private:
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace drillsim
