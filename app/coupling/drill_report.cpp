#include "app/coupling/drill_report.hpp"

#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "bit_model/bit_notes.hpp"

namespace drillsim::app {

// Thresholds: stick-slip severity (max − min)/mean of bit speed — below 0.5 the bit turns smoothly,
// 0.5–1 is torsional oscillation, above 1 the bit stops (full stick-slip); these are the usual field
// bands. Bounce: any lift-off is reported; more than 1% of the time off bottom is called severe.
std::string stick_slip_verdict(double s) {
  if (!(s == s)) return "unknown";
  if (s < 0.5) return "none (smooth rotation)";
  if (s < 1.0) return "torsional oscillation";
  return "stick-slip (the bit stops)";
}

std::string bounce_verdict(long bounces, double off, double duration) {
  if (bounces == 0) return "none (always on bottom)";
  const double frac = duration > 0 ? off / duration : 0;
  return fmt::format("{} lift-off(s), {:.1f}% of the time off bottom{}", bounces, 100 * frac,
                     frac > 0.01 ? " — severe" : "");
}

void print_drill_report(const DrillReport& r) {
  const auto& a = r.with_tool;
  const bool vard = r.vard.active;
  std::string out;
  out += fmt::format("\n=== drillsim report{}: {}{} ===\n",
                     r.synthetic_table ? " on a SYNTHETIC table (a stated cutter law, not DEM)" : "", r.string_name,
                     r.layout.empty() ? "" : ", bit " + r.layout);
  const std::string head_a = vard ? fmt::format("with VARD ({:.3g} Hz, {:.3g} kN)", r.vard.frequency, r.vard.amplitude / 1e3)
                                  : std::string("this run");
  // The second column starts with a space, so a wide figure with its interval never runs into the first.
  out += fmt::format("{:<24}{:>28}{}\n", "", head_a, r.without_tool ? fmt::format(" {:>23}", "without VARD") : "");
  auto row = [&](const std::string& name, const std::string& va, const std::string& vb) {
    out += fmt::format("{:<24}{:>28}{}\n", name, va, r.without_tool ? fmt::format(" {:>23}", vb) : "");
  };
  const auto& b = r.without_tool ? *r.without_tool : a;
  // A run that does not drill (ROP below bit::no_drilling_rop) has no MSE and no ratio over its ROP.
  const auto drills = [](const drillstring::DrillFigures& f) { return f.mean_rop > bit::no_drilling_rop; };
  const auto mse_text = [&](const drillstring::DrillFigures& f) {
    return drills(f) && std::isfinite(f.mse) ? fmt::format("{:.0f}", f.mse / 1e6) : std::string("n/a (no cut)");
  };
  // A figure with its interval where the scene made one: "2.11 [1.90, 2.35]".
  const auto with_iv = [](std::string text, const std::optional<bit::FigureInterval>& iv, double scale,
                          const char* f) {
    if (!iv) return text;
    const auto num = [&](double v) { return std::isfinite(v) ? fmt::format(fmt::runtime(f), v / scale) : std::string("n/a"); };
    return fmt::format("{} [{}, {}]", text, num(iv->low), num(iv->high));
  };
  const auto* iv = r.intervals ? &*r.intervals : nullptr;
  const auto opt = [](const bit::FigureInterval& f) { return std::optional<bit::FigureInterval>(f); };
  const std::optional<bit::FigureInterval> none;
  row("ROP (m/h)", with_iv(fmt::format("{:.2f}", a.mean_rop * 3600), iv ? opt(iv->rop) : none, 1.0 / 3600, "{:.2f}"),
      with_iv(fmt::format("{:.2f}", b.mean_rop * 3600), iv ? iv->rop_without : none, 1.0 / 3600, "{:.2f}"));
  row("WOB at bit (kN)", fmt::format("{:.1f} ± {:.1f}", a.wob_mean / 1e3, a.wob_amplitude / 1e3),
      fmt::format("{:.1f} ± {:.1f}", b.wob_mean / 1e3, b.wob_amplitude / 1e3));
  row("torque on bit (kN m)", with_iv(fmt::format("{:.2f}", a.tob_mean / 1e3), iv ? opt(iv->tob) : none, 1e3, "{:.2f}"),
      with_iv(fmt::format("{:.2f}", b.tob_mean / 1e3), iv ? iv->tob_without : none, 1e3, "{:.2f}"));
  row("bit speed (rpm)", fmt::format("{:.1f}", a.bit_rpm_mean), fmt::format("{:.1f}", b.bit_rpm_mean));
  row("MSE (MPa)", drills(a) ? with_iv(mse_text(a), iv ? opt(iv->mse) : none, 1e6, "{:.0f}") : mse_text(a),
      drills(b) ? with_iv(mse_text(b), iv ? iv->mse_without : none, 1e6, "{:.0f}") : mse_text(b));
  row("stick-slip severity", fmt::format("{:.2f}", a.stick_slip_severity), fmt::format("{:.2f}", b.stick_slip_severity));
  row("bounces", fmt::format("{}", a.bounce_count), fmt::format("{}", b.bounce_count));
  if (r.units == UnitSystem::Field) {  // the same figures in field units (core/field_units.hpp)
    const auto field = [](FieldQuantity q, double si) { return to_field(q, si); };
    row("ROP (ft/h)", fmt::format("{:.1f}", field(FieldQuantity::Rop, a.mean_rop * 3600)),
        fmt::format("{:.1f}", field(FieldQuantity::Rop, b.mean_rop * 3600)));
    row("WOB at bit (klbf)",
        fmt::format("{:.1f} ± {:.1f}", field(FieldQuantity::Force, a.wob_mean), field(FieldQuantity::Force, a.wob_amplitude)),
        fmt::format("{:.1f} ± {:.1f}", field(FieldQuantity::Force, b.wob_mean), field(FieldQuantity::Force, b.wob_amplitude)));
    row("torque on bit (kft lbf)", fmt::format("{:.2f}", field(FieldQuantity::Torque, a.tob_mean)),
        fmt::format("{:.2f}", field(FieldQuantity::Torque, b.tob_mean)));
    row("MSE (psi)", fmt::format("{:.0f}", field(FieldQuantity::Pressure, a.mse)),
        fmt::format("{:.0f}", field(FieldQuantity::Pressure, b.mse)));
  }
  if (iv) out += "[intervals: " + iv->how + "]\n";
  if (r.bottomhole) {
    out += fmt::format("bottomhole pressure: {}", drillstring::describe(*r.bottomhole));
    if (r.units == UnitSystem::Field)
      out += fmt::format(" = {:.0f} psi", to_field(FieldQuantity::Pressure, r.bottomhole->bhp));
    out += "\n";
  }
  out += "verdicts:\n";
  out += fmt::format("  stick-slip: {}\n", stick_slip_verdict(a.stick_slip_severity));
  out += fmt::format("  bit bounce: {}\n", bounce_verdict(a.bounce_count, a.time_off_bottom, 0.0));
  if (vard) out += fmt::format("  VARD transmissibility to the bit: {:.2f}\n", a.vard_transmissibility);
  if (r.without_tool) {
    if (!drills(b)) {
      out += fmt::format("  VARD gain: n/a (the run without VARD does not drill: ROP {:.3g} m/h, below {:.3g} m/h)\n",
                         b.mean_rop * 3600, bit::no_drilling_rop * 3600);
    } else if (!drills(a)) {
      out += "  VARD gain: ROP x0 (the run with VARD does not drill), MSE n/a (no cut with VARD)\n";
    } else {
      std::string gain_iv;
      if (iv && iv->rop_gain) {
        const auto num = [](double v) { return std::isfinite(v) ? fmt::format("x{:.3f}", v) : std::string("n/a"); };
        gain_iv = fmt::format(" [{}, {}]", num(iv->rop_gain->low), num(iv->rop_gain->high));
      }
      out += fmt::format("  VARD gain: ROP x{:.3f}{} ({:+.1f}%), MSE {:+.1f}%\n", a.mean_rop / b.mean_rop, gain_iv,
                         100 * (a.mean_rop / b.mean_rop - 1), 100 * (a.mse / b.mse - 1));
    }
  }
  if (r.ring_rop_cv) out += fmt::format("  ring ROP spread (CV, as loaded): {:.2f}\n", *r.ring_rop_cv);
  if (r.imbalance_fraction) {
    out += fmt::format("  lateral imbalance: {:.1f}% of WOB{}\n", 100 * *r.imbalance_fraction,
                       *r.imbalance_fraction > 0.05 ? " — whirl tendency" : " (balanced)");
  }
  if (r.uncovered_rings && *r.uncovered_rings > 0) out += fmt::format("  uncovered rings: {} — a core is left\n", *r.uncovered_rings);
  out += r.table_comparison;
  if (!r.notes.empty()) {
    out += "plausibility (with VARD where it runs; the bit model at the nominal point for depths):\n";
    for (const auto& n : r.notes) out += "  " + n + "\n";
  }
  const auto pct = [](double a, double b) { return b > 0 ? 100 * (a / b - 1) : 0.0; };
  for (const auto& d : r.dem) {
    if (d.scratch) {  // held to the table's depth: the forces are what is compared
      out += fmt::format("  DEM check, cutter {} (scratch at the table's depth, {:.3f} mm mean, {:.2f} m/s): thrust DEM "
                         "{:.1f} ± {:.1f} kN/m vs applied {:.1f} kN/m ({:+.1f}%); F_h DEM {:.1f} ± {:.1f} vs table "
                         "{:.1f} kN/m ({:+.1f}%)\n",
                         d.number, d.depth_quasi_static_m * 1e3, d.mean_speed_m_per_s, d.thrust_dem_N_per_m / 1e3,
                         d.thrust_dem_stderr_N_per_m / 1e3, d.mean_force_N_per_m / 1e3,
                         pct(d.thrust_dem_N_per_m, d.mean_force_N_per_m), d.horizontal_force_dem_N_per_m / 1e3,
                         d.horizontal_force_dem_stderr_N_per_m / 1e3, d.horizontal_force_quasi_static_N_per_m / 1e3,
                         pct(d.horizontal_force_dem_N_per_m, d.horizontal_force_quasi_static_N_per_m));
      continue;
    }
    out += fmt::format("  DEM check, cutter {}: mean depth DEM {:.3f} ± {:.3f} mm, table quasi-static {:.3f} mm "
                       "(static {:.3f} mm): {:+.1f}%\n",
                       d.number, d.depth_dem_m * 1e3, d.depth_dem_stderr_m * 1e3, d.depth_quasi_static_m * 1e3,
                       d.depth_static_m * 1e3,
                       d.depth_quasi_static_m > 0 ? 100 * (d.depth_dem_m / d.depth_quasi_static_m - 1) : 0.0);
  }
  std::fputs(out.c_str(), stdout);
  std::fflush(stdout);
}

}  // namespace drillsim::app
