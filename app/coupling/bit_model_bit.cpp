#include "app/coupling/bit_model_bit.hpp"

#include <chrono>
#include <numbers>

#include <fmt/format.h>

#include "bit_model/bit_layout_config.hpp"
#include "bit_model/bit_model_config.hpp"
#include "bit_model/response_surface.hpp"
#include "bit_model/settled_share.hpp"
#include "core/error.hpp"
#include "core/grid_config.hpp"

namespace drillsim::app {

bool wants_bit_model(const Config& bit) {
  if (!bit.has("kind")) return false;
  const std::string k = bit.string("kind");
  return k == "bit_model";
}

BitModelBit make_bit_model_bit(const Config& bit, const drillstring::DrillSetup& setup, double nominal_wob,
                               double nominal_rpm, double bhp) {
  (void)setup;
  BitModelBit out;
  const bit::ModelSettings settings = bit::read_model_settings(bit.child_or_empty("model"));
  InterpolationOptions pin;
  pin.scheme = settings.options.scheme;
  std::vector<bit::TableSpec> tables = bit::read_table_specs(bit, pin);
  out.table_recipe_hash = tables.front().table.recipe_hash;
  out.table_file = tables.front().table.source_name;
  bit::BitLayout layout = bit::read_bit_layout(bit.child_or_include("layout"));
  out.settled_share = bit.string("share", "as_loaded", {"as_loaded", "settled"}) == "settled";

  const Config sf = bit.child_or_empty("surface");
  constexpr double rpm_to_rad_s = 2.0 * std::numbers::pi / 60.0;
  bit::ResponseGridSpec spec;
  spec.wob = sf.has("wob") ? read_grid(sf, "wob", Quantity::Force, Bounds::non_negative())
                           : make_grid(0.0, 2.5 * nominal_wob, 41, false);
  std::vector<double> rpm = sf.has("rpm") ? read_grid(sf, "rpm", Quantity::AngularSpeed, Bounds::positive(), rpm_to_rad_s)
                                          : make_grid(0.1 * nominal_rpm * rpm_to_rad_s, 2.5 * nominal_rpm * rpm_to_rad_s, 30, false);
  for (double w : rpm) spec.rpm.push_back(w / rpm_to_rad_s);
  spec.bhp = {bhp};
  spec.settled = out.settled_share;

  out.model = std::make_unique<bit::BitModel>(std::move(layout), std::move(tables), settings.options);
  const auto t0 = std::chrono::steady_clock::now();
  const bit::ResponseSurface surface = bit::ResponseSurface::build(*out.model, spec);
  out.surface_build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.surface_points = spec.wob.size() * spec.rpm.size();

  drillstring::ResponseSurface rs;
  rs.wob = surface.wob();
  rs.omega = surface.omega();
  rs.bhp = surface.bhp();
  rs.rop = surface.rop_grid();
  rs.tob = surface.tob_grid();
  rs.source = fmt::format("bit model of {} over {}", out.model->layout().name, out.table_file);
  rs.validate();
  const bool allow_clamp = settings.options.range.clamp;
  out.response = std::make_unique<drillstring::ResponseSurfaceBit>(std::move(rs), allow_clamp);

  // The share of the nominal WOB among the cutters.
  std::vector<double> forces;
  if (out.settled_share) {
    bit::OperatingPoint op{nominal_wob, nominal_rpm, bhp};
    forces = bit::settle_forces(*out.model, op).forces;
  } else {
    forces = out.model->as_loaded_forces(nominal_wob);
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
