// scene: ucs — material genesis (cached) and the UCS or biaxial test (cutter_dem/ucs/).
#include <fmt/format.h>

#include "app/scenes/scene_factories.hpp"
#include "core/progress.hpp"
#include "cutter_dem/genesis/genesis.hpp"
#include "cutter_dem/ucs/ucs_config.hpp"
#include "cutter_dem/ucs/ucs_output.hpp"
#include "cutter_dem/ucs/ucs_summary.hpp"

namespace drillsim::app {
namespace {

class UcsScene : public Scene {
 public:
  UcsScene(dem::UcsScene u, std::string recipe) : u_(std::move(u)), recipe_(std::move(recipe)) {}
  std::string describe() const override {
    return fmt::format("{} test of {} (R_min {:.3g} mm, {:.0f} x {:.0f} mm{})",
                       u_.test.confining_stress > 0 ? "biaxial" : "UCS", u_.material.name,
                       u_.material.radius_min * 1e3, u_.test.width * 1e3, u_.test.height * 1e3,
                       u_.test.confining_stress > 0 ? fmt::format(", confining {:.3g} MPa", u_.test.confining_stress / 1e6)
                                                    : std::string());
  }
  void run(const RunContext& ctx, Summary& summary) override {
    bool reused = false;
    std::filesystem::path file;
    const dem::Specimen sp = dem::cached_specimen(
        dem::GenesisRecipe::of(u_.material, u_.test.width, u_.test.height, u_.test.isotropic_stress), &reused, &file);
    inform(fmt::format("specimen {} ({}): {} grains, {} touching pairs", file.string(), reused ? "reused" : "made",
                       sp.size(), sp.touch_a.size()));
    Progress progress("UCS test", 1.0, "");
    const dem::UcsResult r = dem::run_ucs_test(sp, u_.material, u_.test,
                                               [&](double f, const std::string& note) { progress.update(f, note); });
    progress.finish(r.stop_reason);
    dem::write_ucs_results(ctx.out_dir, r, sp, recipe_);
    dem::fill_ucs_summary(summary, r, sp, u_, reused, file);
  }

 private:
  dem::UcsScene u_;
  std::string recipe_;
};

}  // namespace

std::unique_ptr<Scene> make_ucs_scene(const Config& root) {
  dem::UcsScene u = dem::read_ucs_scene(root);
  return std::make_unique<UcsScene>(std::move(u), root.resolved_yaml_of_this());
}

}  // namespace drillsim::app
