#pragma once
// A table made from scratches, (re)inverted from the scratches it keeps (docs/surrogate_table.md,
// "A table made from scratches"; decisions 102-104): every column's knots (core/scratch_inversion.hpp)
// from the per-point means in table.scratch_source, then each force of the table's axis inverted
// under a rule below the shallowest scratch. The sweep's assembly fills a table this way, and the
// bit and drill scenes' intervals read the same table under the other rule (the rule is an
// assumption, so its effect belongs in the interval).
#include <optional>
#include <string>
#include <vector>

#include "core/scratch_inversion.hpp"
#include "core/surrogate_table.hpp"

namespace drillsim {

/// The depth of cut, in smallest grain radii, from which the scratch response stops changing with the
/// grain size (measured: docs/cutting.md, "Depth of cut and grain size are one variable"; decision
/// 123). A bonded-particle model has no length but its grains', so a scratch's ε = F_h/d and
/// σ = F_v/d depend on d/R_min: on the default table's recipe at 30 MPa (three grain sizes, 0.5,
/// 0.35, 0.25 mm, on one curve) they fall from 450 / 200 MPa at d = R_min to 117 / 56 MPa at 12 R_min
/// and are within 7 % of that from ~8 R_min on; at 2–4 R_min they are 1.5–2.3× it. At 15 MPa the
/// curve levels about as early; at 5 MPa it still falls at 8.6 R_min, so at low pressure 8 is a
/// lower bound. A measured figure of this model and this recipe, not a law of rock.
inline constexpr double kResolvedDepthInGrains = 8.0;

/// "extend" / "origin", or nothing.
std::optional<BelowShallowest> below_shallowest_from(const std::string& name);

/// Sets every case of `table` (force first, then the scratches' other axes; table.scratch_source
/// present) from its column's scratches under `rule`: done with its depth, F_h, errors and a note
/// where no scratch brackets the force (below the shallowest, above the deepest); failed where the
/// column has no knot. Case infos (seeds, cost) are kept; `column_notes[c]` (if given) is appended to
/// every done case's note of column c (e.g. a failed scratch) and to a failed case's reason. The
/// source's knots, pooled counts and rule are refreshed.
void invert_scratch_columns(SurrogateTable& table, BelowShallowest rule,
                            const std::vector<std::string>& column_notes = {});

/// The same table under another rule below the shallowest scratch (its recipe hash says so). A table
/// not made from scratches is returned as it is.
SurrogateTable with_below_shallowest_rule(const SurrogateTable& table, BelowShallowest rule);

/// The same scratches inverted at another force axis (`forces`, ascending, > 0) under `rule`: the
/// scratches' other axes kept, each case's seeds and cost taken from its column, a failed scratch
/// named in its column's notes. No DEM run: a table scene whose force axis or rule changed makes its
/// table this way (decision 108). Provenance (recipe, hash) is the caller's to set; the code version
/// stays the scratches'. Throws std::logic_error when `table` keeps no scratches.
SurrogateTable reinverted_at(const SurrogateTable& table, const std::vector<double>& forces, BelowShallowest rule);

}  // namespace drillsim
