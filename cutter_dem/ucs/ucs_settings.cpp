#include "cutter_dem/ucs/ucs_settings.hpp"

#include "core/error.hpp"

namespace drillsim::dem {

void UcsSettings::validate() const {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("ucs: " + what);
  };
  need(width > 0 && height > 0, "specimen width and height must be > 0");
  need(platen_speed > 0, "platen_speed must be > 0");
  need(confining_stress >= 0, "confining_stress must be >= 0");
  if (const std::string why = numerics.check(); !why.empty()) need(false, why);
  need(post_peak_fraction > 0 && post_peak_fraction < 1, "post_peak_fraction must be in (0, 1)");
  need(max_axial_strain > 0 && max_axial_strain < 0.5, "max_axial_strain must be in (0, 0.5)");
  need(record_every >= 1, "record_every must be >= 1");
}

}  // namespace drillsim::dem
