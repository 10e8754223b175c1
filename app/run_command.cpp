#include <omp.h>

#include <chrono>
#include <cstdio>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/mpi_session.hpp"
#include "app/portable_math.hpp"
#include "app/scene_registry.hpp"
#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/version.hpp"

namespace drillsim::app {
namespace fs = std::filesystem;

namespace {

struct PreparedScene {
  std::string kind;
  std::unique_ptr<Scene> scene;
  std::string resolved_yaml;
};

// Read the whole scene and check it; nothing is run and nothing written.
PreparedScene prepare(const fs::path& file, const std::vector<std::string>& overrides) {
  const Config root = Config::load(file, overrides);
  const std::string kind = root.string("scene", std::nullopt, scene_kinds());
  const SceneFactory factory = find_scene_factory(kind);
  if (!factory) root.fail("scene", "unknown scene kind '" + kind + "'");
  PreparedScene p;
  p.kind = kind;
  p.scene = factory(root);
  root.finish();
  p.resolved_yaml = root.resolved_yaml();
  return p;
}

void report_error(const char* what, const std::exception& e) { std::fprintf(stderr, "drillsim: %s: %s\n", what, e.what()); }

}  // namespace

int run_command(const RunOptions& opt) {
  Progress::set_quiet(opt.quiet);
  PreparedScene p;
  try {
    p = prepare(opt.scene, opt.overrides);
  } catch (const InputError& e) {
    report_error("bad input", e);
    return 2;
  } catch (const std::exception& e) {
    report_error("bad input", e);
    return 2;
  }
  RunContext ctx;
  ctx.scene_file = opt.scene;
  ctx.out_dir = opt.out_dir.empty() ? fs::path("out") / opt.scene.stem() : opt.out_dir;
  ctx.threads = opt.threads > 0 ? opt.threads : omp_get_num_procs();
  ctx.quiet = opt.quiet;
  ctx.make_plots = !opt.no_plots;
  if (const MpiSession* mpi = MpiSession::current()) {
    ctx.process = mpi->rank();
    ctx.process_count = mpi->size();
  }
  const bool writer = ctx.process == 0;  // with MPI, only the first process writes the outputs
  if (!writer) Progress::set_quiet(true);
  omp_set_num_threads(ctx.threads);
  inform(fmt::format("{}: {} -> {}", version_string(), p.scene->describe(), ctx.out_dir.string()));

  Summary summary;
  summary.set("scene", p.kind);
  summary.set("scene_file", fs::absolute(opt.scene).lexically_normal().string());
  summary.set("threads", ctx.threads);
  summary.set("portable_math", portable_math_pinned());  // docs/reproducibility.md
  summary.set("processes", ctx.process_count);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    fs::create_directories(ctx.out_dir);
    if (writer) write_text_atomically(ctx.out_dir / "scene.resolved.yaml",
                          fmt::format("# {} resolved from {} with every default filled in\n{}", version_string(),
                                      opt.scene.string(), p.resolved_yaml));
    p.scene->run(ctx, summary);
  } catch (const SimulationError& e) {
    report_error("simulation failed", e);
    summary.set("status", "failed");
    summary.set("error", e.what());
    if (writer) summary.write(ctx.out_dir / "summary.json");
    return 1;
  } catch (const InputError& e) {
    report_error("bad input", e);
    return 2;
  } catch (const std::exception& e) {
    report_error("error", e);
    return 1;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!summary.has("wall_seconds")) summary.set("wall_seconds", wall);
  summary.set("status", "done");
  if (!writer) return 0;
  summary.write(ctx.out_dir / "summary.json");
  if (ctx.make_plots) plot_command(ctx.out_dir);
  inform(fmt::format("done in {:.1f} s: {}", wall, (ctx.out_dir / "summary.json").string()));
  return 0;
}

int validate_command(const fs::path& scene, const std::vector<std::string>& overrides) {
  try {
    const PreparedScene p = prepare(scene, overrides);
    std::printf("%s: ok (%s)\n", scene.string().c_str(), p.scene->describe().c_str());
    return 0;
  } catch (const std::exception& e) {
    report_error("bad input", e);
    return 2;
  }
}

}  // namespace drillsim::app
