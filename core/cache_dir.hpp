#pragma once
// Where reusable, content-addressed results (specimens, surrogate tables built on demand) are kept.
// $DRILLSIM_CACHE_DIR if set, else $XDG_CACHE_HOME/drillsim, else ~/.cache/drillsim, else
// ./.drillsim-cache. Entries are named by recipe hash, so a stale entry is never picked up by a
// different recipe, and deleting the folder only costs recomputation.
#include <filesystem>
#include <string>

namespace drillsim {
/// The cache folder for `kind` ("specimens", "tables"), created if missing.
std::filesystem::path cache_dir(const std::string& kind);
}  // namespace drillsim
