#pragma once
// Content hashes for recipes (specimens, tables): the same recipe text gives the same hash on every
// machine and run, so stored specimens and tables can be found again and reused.
#include <cstdint>
#include <string>
#include <string_view>

namespace drillsim {
/// 64-bit FNV-1a of the bytes.
std::uint64_t fnv1a64(std::string_view bytes);
/// The hash as 16 lowercase hex digits (used in file names and HDF5 attributes).
std::string recipe_hash(std::string_view recipe_text);
}  // namespace drillsim
