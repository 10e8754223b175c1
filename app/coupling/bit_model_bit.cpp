#include "app/coupling/bit_model_bit.hpp"

#include <chrono>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

#include "bit_model/bit_layout_config.hpp"
#include "bit_model/figure_interval.hpp"
#include "bit_model/settled_share.hpp"
#include "core/error.hpp"
#include "core/grid_config.hpp"
#include "cutter_dem/sweep/table_sweep_config.hpp"

namespace drillsim::app {
namespace fs = std::filesystem;

bool wants_bit_model(const Config& bit) {
  if (!bit.has("kind")) return false;
  const std::string k = bit.string("kind");
  return k == "bit_model";
}

namespace {
/// The table scene named under `table_scene`, read and checked completely now.
TablePlan read_table_scene(const Config& ts) {
  const std::string kind = ts.string("scene");
  if (kind != "table") ts.fail("scene", fmt::format("'{}' is not a table scene (scene: table)", kind));
  return TablePlan(dem::read_table_sweep(ts));
}
}  // namespace

BitModelBitSpec read_bit_model_bit(const Config& bit, double nominal_wob, double nominal_rpm, double bhp) {
  BitModelBitSpec spec;
  spec.nominal_wob = nominal_wob;
  spec.nominal_rpm = nominal_rpm;
  spec.bhp = bhp;
  spec.settings = bit::read_model_settings(bit.child_or_empty("model"));
  if (bit.has("table_scene")) {
    if (bit.has("tables")) bit.fail("table_scene", "a table scene makes one table: name it under 'table', not 'tables'");
    const Config ts = bit.child_or_include("table_scene");
    spec.table_scene_file = ts.file().string();
    spec.table_plan = read_table_scene(ts);
    const fs::path made = spec.table_plan->sweep.output;
    if (bit.has("table")) {
      spec.tables = bit::read_table_refs(bit, false);
      if (!bit::same_file(spec.tables.front().file, made)) {
        bit.fail("table", fmt::format("names {} but the table scene writes {}", spec.tables.front().file.string(),
                                      made.string()));
      }
    } else {
      bit::TableRef ref;
      ref.file = made;
      ref.where = bit.where("table_scene");
      spec.tables.push_back(ref);
    }
  } else {
    spec.tables = bit::read_table_refs(bit, false);
    for (const auto& t : spec.tables) {
      if (!fs::exists(t.file)) {
        throw InputError(fmt::format("{}: no table file {}; make it with its table scene (drillsim run TABLE_SCENE), "
                                     "or name that scene under 'bit.table_scene' so this scene makes it when missing",
                                     t.where, t.file.string()));
      }
    }
  }
  spec.layout = bit::read_bit_layout(bit.child_or_include("layout"));
  if (bit.has("compare_layouts")) {
    for (const std::string& name : bit.string_list("compare_layouts")) {
      fs::path p = name;
      if (p.is_relative()) p = bit.file().parent_path() / p;
      if (!fs::exists(p)) bit.fail("compare_layouts", fmt::format("file '{}' does not exist", p.string()));
      const Config c = Config::load(p.lexically_normal());
      spec.compare_layouts.push_back(bit::read_bit_layout(c));
      c.finish();
      if (spec.compare_layouts.back().name == spec.layout.name) {
        bit.fail("compare_layouts", fmt::format("layout '{}' is the scene's own layout", spec.layout.name));
      }
    }
  }
  spec.compare_tables = bit::read_compared_tables(bit, spec.tables);
  spec.settled_share = bit.string("share", "as_loaded", {"as_loaded", "settled"}) == "settled";
  spec.rock = bit::read_rock_strength(bit.child_or_empty("rock"));

  const Config sf = bit.child_or_empty("surface");
  constexpr double rpm_to_rad_s = 2.0 * std::numbers::pi / 60.0;
  spec.grid.wob = sf.has("wob") ? read_grid(sf, "wob", Quantity::Force, Bounds::non_negative())
                                : make_grid(0.0, 2.5 * nominal_wob, 41, false);
  std::vector<double> rpm = sf.has("rpm") ? read_grid(sf, "rpm", Quantity::AngularSpeed, Bounds::positive(), rpm_to_rad_s)
                                          : make_grid(0.1 * nominal_rpm * rpm_to_rad_s, 2.5 * nominal_rpm * rpm_to_rad_s, 30, false);
  for (double w : rpm) spec.grid.rpm.push_back(w / rpm_to_rad_s);
  spec.grid.bhp = {bhp};
  spec.grid.settled = spec.settled_share;
  // A table that exists now is checked now (axes, pins), before any work.
  if (!spec.needs_table()) {
    InterpolationOptions pin;
    pin.scheme = spec.settings.options.scheme;
    (void)bit::load_table_specs(spec.tables, pin);
  }
  for (const bit::ComparedTable& c : spec.compare_tables) {  // compared tables are never made here: read them now
    InterpolationOptions pin;
    pin.scheme = spec.settings.options.scheme;
    (void)bit::load_table_specs({c.ref}, pin);
  }
  return spec;
}

BitModelBit build_bit_model_bit(const BitModelBitSpec& spec) {
  BitModelBit out;
  InterpolationOptions pin;
  pin.scheme = spec.settings.options.scheme;
  std::vector<bit::TableSpec> tables = bit::load_table_specs(spec.tables, pin);
  if (spec.depth_shift_k != 0 || spec.force_shift_k != 0) {
    tables = bit::shifted_tables(std::move(tables), spec.depth_shift_k, spec.force_shift_k);
  }
  if (spec.other_scratch_rule) {
    if (auto other = bit::other_scratch_rule_tables(tables)) tables = std::move(*other);
  }
  out.table_recipe_hash = tables.front().table.recipe_hash;
  out.table_file = tables.front().table.source_name;
  out.settled_share = spec.settled_share;

  out.model = std::make_unique<bit::BitModel>(spec.layout, std::move(tables), spec.settings.options);
  const auto t0 = std::chrono::steady_clock::now();
  const bit::ResponseSurface surface = bit::ResponseSurface::build(*out.model, spec.grid);
  out.surface_build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.surface_points = spec.grid.wob.size() * spec.grid.rpm.size();
  out.surface_counts = surface.build_counts();

  drillstring::ResponseSurface rs;
  rs.wob = surface.wob();
  rs.omega = surface.omega();
  rs.bhp = surface.bhp();
  rs.rop = surface.rop_grid();
  rs.tob = surface.tob_grid();
  rs.source = fmt::format("bit model of {} over {}", out.model->layout().name, out.table_file);
  rs.validate();
  const bool allow_clamp = spec.settings.options.range.clamp;
  out.response = std::make_unique<drillstring::ResponseSurfaceBit>(std::move(rs), allow_clamp);

  // The share of the nominal WOB among the cutters.
  std::vector<double> forces;
  if (out.settled_share) {
    bit::OperatingPoint op{spec.nominal_wob, spec.nominal_rpm, spec.bhp};
    forces = bit::settle_forces(*out.model, op).forces;
  } else {
    forces = out.model->as_loaded_forces(spec.nominal_wob);
  }
  double total = 0;
  for (double f : forces) total += f;
  if (!(total > 0)) throw InputError("bit model: the nominal WOB gives no force on any cutter");
  for (std::size_t i = 0; i < forces.size(); ++i) {
    const auto& c = out.model->layout().cutters[i];
    out.shares.push_back(forces[i] / total);
    out.widths.push_back(c.swept_width());
    out.radii.push_back(c.radius);
  }
  return out;
}

}  // namespace drillsim::app
