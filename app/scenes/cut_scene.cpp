// scene: cut — one PDC cutter cutting a bonded-particle rock under a prescribed vertical force
// (cutter_dem/cutting/).
#include <fmt/format.h>

#include "app/scenes/scene_factories.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "cutter_dem/cutting/cut_config.hpp"
#include "cutter_dem/cutting/cut_output.hpp"
#include "cutter_dem/cutting/cut_run.hpp"
#include "cutter_dem/cutting/cut_sampling.hpp"
#include "cutter_dem/genesis/genesis.hpp"

namespace drillsim::app {
namespace {

class CutScene : public Scene {
 public:
  CutScene(dem::cutting::CutSetup s, std::string yaml) : s_(std::move(s)), yaml_(std::move(yaml)) {}
  std::string describe() const override {
    const bool scratch = s_.control == dem::cutting::CutControl::Depth;
    return fmt::format("{} of {} (R_min {:.3g} mm, {:.0f} x {:.0f} mm): {}, speed {}, pressure {}, {}",
                       scratch ? "scratch" : "cut", s_.material.name, s_.material.radius_min * 1e3,
                       s_.specimen.length * 1e3, s_.specimen.depth * 1e3,
                       scratch ? (s_.depth_varies() ? "depth of cut " + s_.depth_profile.describe() + " m"
                                                    : fmt::format("depth of cut {:g} mm", 1e3 * s_.depth_of_cut))
                               : "force " + s_.force.describe(),
                       s_.speed.describe(), s_.bhp.describe(),
                       s_.stop.duration > 0 ? fmt::format("{:g} s", s_.stop.duration)
                                            : fmt::format("{:g} m", s_.stop.cut_length));
  }
  void run(const RunContext& ctx, Summary& summary) override {
    dem::cutting::CutSetup s = s_;
    s.threads = std::max(s.threads, ctx.threads);
    // The process as it stands before the specimen is built: the summary's memory above the start (decision 97).
    const dem::MemoryMark memory_at_start = dem::MemoryMark::now();
    for (const std::string& w : dem::cutting::undersampled_profiles(s)) inform("warning: " + w, true);  // said up front
    bool reused = false;
    std::filesystem::path file;
    dem::Specimen sp = dem::cached_specimen(dem::cutting::specimen_recipe(s), &reused, &file);
    inform(fmt::format("specimen {} ({}): {} grains, {} touching pairs", file.string(), reused ? "reused" : "made",
                       sp.size(), sp.touch_a.size()));
    Progress progress("cut", 1.0, "");
    dem::cutting::CutRunOptions opt;
    opt.progress = [&](double f, const std::string& note) { progress.update(f, note); };
    dem::cutting::CutResult partial;
    opt.partial = &partial;
    opt.memory_at_start = memory_at_start;
    dem::cutting::CutResult r;
    try {
      r = dem::cutting::run_cut(s, std::move(sp), opt);  // sp is emptied once the world is built
    } catch (const SimulationError&) {
      // Keep what the failed run did (e.g. the descent to the bottom) for plotting: `drillsim plot`.
      progress.finish("failed");
      if (!partial.series.time_s.empty()) {
        partial.specimen_reused = reused;
        if (ctx.process == 0) dem::cutting::write_cut_results(ctx.out_dir, s, partial, yaml_);
        dem::cutting::fill_cut_summary(summary, s, partial);
      }
      throw;
    }
    r.specimen_reused = reused;
    progress.finish(r.stop_reason);
    if (ctx.process == 0) dem::cutting::write_cut_results(ctx.out_dir, s, r, yaml_);
    dem::cutting::fill_cut_summary(summary, s, r);
  }

 private:
  dem::cutting::CutSetup s_;
  std::string yaml_;
};

}  // namespace

std::unique_ptr<Scene> make_cut_scene(const Config& root) {
  dem::cutting::CutSetup s = dem::cutting::read_cut_setup(root);
  return std::make_unique<CutScene>(std::move(s), root.resolved_yaml_of_this());
}

}  // namespace drillsim::app
