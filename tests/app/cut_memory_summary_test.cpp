// A cut's summary gives its memory (issue 17 item 4; decisions 65, 97): the whole process's peak resident
// set, the resident set just before the specimen was built, the peak above it (what the cut added) and each
// over the particles, and the world's arrays. Checked on a small coarse cut: every figure positive, the
// parts within the whole, and each per-particle figure its total over the particles.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using drillsim::testing::fresh_run_dir;
using drillsim::testing::run_drillsim;
using drillsim::testing::summary_of;

TEST(CutMemorySummary, PeakAboveTheStartIsPositiveWithinTheProcessPeakAndPerParticleIsItOverTheParticles) {
  const fs::path dir = fresh_run_dir("CutMemorySummary", "keys");
  const std::string src = DRILLSIM_SOURCE_DIR;
  const fs::path scene = dir / "cut.yaml";
  std::ofstream(scene) << "scene: cut\nmaterial: " << src << "/configs/materials/carthage_limestone.yaml\ncutter: "
                       << src << "/configs/cutters/pdc_13mm_20deg.yaml\nfidelity: coarse\n"
                       << "specimen: {length: 80 mm, depth: 20 mm, radius_min: 1.4 mm, seed: 3}\n"
                       << "loading: {force: 0.4 MN/m, speed: 2 m/s, pressure: 0 MPa}\n"
                       << "stop: {duration: 0 s, cut_length: 5 mm}\n";
  const auto r = run_drillsim("run " + scene.string() + " --out " + (dir / "out").string() +
                              " --threads 1 --quiet --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = summary_of(dir / "out");
  const double n = s.at("particles").get<double>();
  ASSERT_GT(n, 50);
  const double peak = s.at("peak_rss_bytes").get<double>(), start = s.at("rss_at_start_bytes").get<double>(),
               above = s.at("peak_rss_above_start_bytes").get<double>(), world = s.at("world_arrays_bytes").get<double>();
  // The program alone is megabytes (libraries mapped): a resident set under 1 MiB or over 1 GiB is not this run.
  EXPECT_GT(start, 1 << 20);
  EXPECT_LT(peak, 1 << 30);
  EXPECT_GT(above, 0.0);  // the specimen, the world and the outputs were made after the mark
  EXPECT_LE(start + above, peak * (1 + 1e-12));  // the peak since the mark is part of the process's peak
  // The world's arrays: some hundreds of bytes per particle (the DEM benchmarks' 388-756 B), not nothing nor megabytes.
  EXPECT_GT(world / n, 100.0);
  EXPECT_LT(world / n, 20000.0);
  EXPECT_NEAR(s.at("peak_rss_bytes_per_particle").get<double>(), peak / n, 1e-9 * peak / n);
  EXPECT_NEAR(s.at("peak_rss_above_start_bytes_per_particle").get<double>(), above / n, 1e-9 * (1 + above / n));
  EXPECT_NEAR(s.at("world_arrays_bytes_per_particle").get<double>(), world / n, 1e-9 * world / n);
  fs::remove_all(dir);
}

}  // namespace
