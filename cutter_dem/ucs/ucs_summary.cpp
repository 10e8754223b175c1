#include "cutter_dem/ucs/ucs_summary.hpp"

#include "cutter_dem/engine/crack_records.hpp"

#include <algorithm>

#include "cutter_dem/genesis/genesis_recipe.hpp"
#include "cutter_dem/engine/run_cost_keys.hpp"

namespace drillsim::dem {

void fill_ucs_summary(Summary& s, const UcsResult& r, const Specimen& sp, const UcsScene& u, bool reused,
                      const std::filesystem::path& specimen_file) {
  s.set("youngs_modulus_Pa", r.figures.youngs_modulus);
  s.set("poisson_ratio", r.figures.poisson_ratio);
  s.set("ucs_Pa", r.figures.ucs);
  set_crack_counts(s, r.cracks);
  set_run_cost_keys(s, r);
  set_numerics_keys(s, u.test.numerics);
  s.set("platen_speed_m_per_s", u.test.platen_speed);
  s.set("strain_rate_per_s", 2.0 * u.test.platen_speed / r.height0);
  s.set("confining_stress_Pa", u.test.confining_stress);
  s.set("radius_min_m", u.material.radius_min);
  s.set("specimen_width_m", r.width0);
  s.set("specimen_height_m", r.height0);
  s.set("porosity", sp.porosity);
  // genesis ran at the reference stiffness (GenesisRecipe::of): the stress this material carries
  s.set("genesis_isotropic_stress_Pa", sp.isotropic_stress * u.material.contact_modulus /
                                           GenesisRecipe::reference_contact_modulus);
  s.set("interior_porosity", sp.interior_porosity);
  s.set("genesis_contacts_per_grain", sp.mean_contacts());
  s.set("floaters_grown", static_cast<std::int64_t>(sp.floaters_grown));
  s.set("floaters_removed", static_cast<std::int64_t>(sp.floaters_removed));
  s.set("axial_strain_at_peak", r.figures.strain_at_peak);
  s.set("axial_strain_at_half_peak", r.figures.strain_at_half_peak);
  // Only a test run on to large strain (post_peak_fraction low, max_axial_strain a few %) has one.
  if (r.residual.reached) {
    s.set("residual_axial_stress_Pa", r.residual.stress);
    s.set("residual_over_peak", r.residual.stress / r.figures.ucs);
    s.set("residual_window_axial_strain_from", r.residual.from_strain);
    s.set("residual_window_axial_strain_to", r.residual.to_strain);
  }
  s.set("specimen_reused", reused);
  s.set("specimen_file", specimen_file.string());
  s.set("fidelity", u.fidelity);
  s.set("stop_reason", r.stop_reason);
}

}  // namespace drillsim::dem
