#pragma once
// Versions of the DEM code, derived from its sources at build time (cmake/code_version.cmake):
// each is a hash of the files that shape one kind of cached result, so that a result made by other
// code is never taken from a cache (docs/decisions.md, decision 20). They change with any edit of
// those files, comments included: a cache is then made again, never wrongly reused.
#include <string_view>

namespace drillsim::dem {

/// Hash of the code that makes a specimen: the engine, genesis, the material, the random numbers.
std::string_view specimen_code_version();

/// Hash of the code that makes a cut's result: the above, the cutting scene and the table sweep,
/// the time profiles and the steady-state estimator.
std::string_view cut_code_version();

}  // namespace drillsim::dem
