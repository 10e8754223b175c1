// scene: drill — the drillstring ODE with a bit response, a VARD tool optional.
// Thin: the drillstring module reads its structs (drillstring_config.cpp) and does the work.
#include <fmt/format.h>

#include "app/scenes/scene_factories.hpp"
#include "core/progress.hpp"
#include "drillstring/drill_figures.hpp"
#include "drillstring/drill_output.hpp"
#include "drillstring/drillstring_config.hpp"

namespace drillsim::app {
namespace {
namespace ds = drillstring;

class DrillScene : public Scene {
 public:
  DrillScene(ds::DrillSetup setup, std::unique_ptr<ds::BitResponse> bit)
      : setup_(std::move(setup)), bit_(std::move(bit)), model_(setup_, *bit_) {}

  std::string describe() const override {
    return fmt::format("drill: {} ({} nodes), {}, {:.3g} s{}", setup_.string.name, model_.chain().nodes(),
                       bit_->describe(), setup_.duration,
                       setup_.vard.active ? fmt::format(", VARD {:.4g} Hz {:.4g} kN", setup_.vard.frequency,
                                                        setup_.vard.amplitude / 1e3)
                                          : std::string());
  }

  void run(const RunContext& ctx, Summary& summary) override {
    const ds::DrillResult r = ds::simulate(model_, !ctx.quiet);
    const ds::DrillFigures fig = ds::drill_figures(model_, r);
    ds::write_drill_results(ctx.out_dir / "results.h5", model_, r);
    ds::fill_drill_summary(summary, model_, r, fig);
    inform(fmt::format("drill: ROP {:.2f} m/h, WOB {:.1f} ± {:.1f} kN, {} bounces, stick-slip {:.2f}, {:.0f}x real time",
                       fig.mean_rop * 3600, fig.wob_mean / 1e3, fig.wob_amplitude / 1e3, fig.bounce_count,
                       fig.stick_slip_severity, fig.realtime_factor));
  }

 private:
  ds::DrillSetup setup_;
  std::unique_ptr<ds::BitResponse> bit_;
  ds::DrillModel model_;
};
}  // namespace

std::unique_ptr<Scene> make_drill_scene(const Config& root) {
  ds::DrillSetup setup = ds::read_drill_setup(root);
  // The bit: an analytic law or a response-surface file, both made by the drillstring module.
  // A bit-model bit (`kind: bit_model` with a layout and its table) is to be wired here: evaluate
  // the bit model on a WOB × speed grid into a ds::ResponseSurface and hand it to ResponseSurfaceBit.
  auto bit = ds::make_bit(ds::read_bit_spec(root.child_or_empty("bit"), setup.string));
  return std::make_unique<DrillScene>(std::move(setup), std::move(bit));
}

}  // namespace drillsim::app
