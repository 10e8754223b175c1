// The same binary gives the same bits on any x86-64 machine (docs/reproducibility.md): one machine
// stands in for one without the optional vector instructions by masking them off (glibc's
// GLIBC_TUNABLES), so that libm would take its other code paths. A pressured cut (the fluid
// pressure's arcs call atan2, acos, sin, cos) from genesis on, in fresh caches, on 1 and 2 threads.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace drillsim::testing {
namespace fs = std::filesystem;

namespace {
nlohmann::json summary_in(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}
}  // namespace

TEST(Reproducibility, CutIsBitIdenticalWithTheVectorUnitsOptionalInstructionsMaskedOff) {
  const fs::path root = fs::temp_directory_path() / ("drillsim_repro_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string src = DRILLSIM_SOURCE_DIR;
  const fs::path scene = root / "cut.yaml";
  std::ofstream(scene) << "scene: cut\nmaterial: " << src << "/configs/materials/carthage_limestone.yaml\ncutter: "
                       << src << "/configs/cutters/pdc_13mm_20deg.yaml\nfidelity: coarse\n"
                       << "specimen: {length: 80 mm, depth: 20 mm, radius_min: 1.4 mm, seed: 3}\n"
                       << "loading: {force: 0.4 MN/m, speed: 2 m/s, pressure: 10 MPa}\n"
                       << "stop: {duration: 0 s, cut_length: 10 mm}\n";
  auto run_with = [&](const std::string& name, const std::string& env, int threads) {
    const fs::path out = root / name;
    const std::string cmd = env + " DRILLSIM_CACHE_DIR=" + (root / (name + "_cache")).string() + " " +
                            std::string(DRILLSIM_BINARY_DIR) + "/drillsim run " + scene.string() + " --out " +
                            out.string() + " --threads " + std::to_string(threads) + " --quiet > " +
                            (root / (name + ".log")).string() + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return summary_in(out);
  };
  const nlohmann::json native = run_with("native", "", 1);
  const nlohmann::json masked = run_with("masked", "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-AVX512F", 2);
  EXPECT_TRUE(native.at("portable_math").get<bool>());
  EXPECT_TRUE(masked.at("portable_math").get<bool>());
  for (const char* k : {"mean_cut_depth_m", "final_cut_depth_m", "mean_horizontal_force_N_per_m",
                        "mean_vertical_force_N_per_m", "cracks_tensile", "cracks_shear", "mse_Pa"}) {
    ASSERT_TRUE(native.contains(k)) << k;
    EXPECT_EQ(native.at(k).dump(), masked.at(k).dump()) << k;
  }
  fs::remove_all(root);
}

}  // namespace drillsim::testing
