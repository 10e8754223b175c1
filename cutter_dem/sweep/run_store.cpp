#include "cutter_dem/sweep/run_store.hpp"

#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace drillsim::dem {
namespace fs = std::filesystem;
using nlohmann::json;

RunStore::RunStore(fs::path dir, const std::string& recipe_hash, std::size_t run_count)
    : dir_(std::move(dir)), run_count_(run_count) {
  fs::create_directories(dir_);
  // Joined before the manifest is read: a last process removing the folder holds it exclusively,
  // and FileLock takes the lock again on the new file if the folder went while this one waited.
  member_.emplace(FileLock::acquire(dir_ / "store.lock", FileLock::Mode::shared));
  // Read or made by one sharer at a time (two made at once would share a temporary name in one process).
  const FileLock manifest_lock = FileLock::acquire(dir_ / "manifest.lock", FileLock::Mode::exclusive);
  const fs::path manifest = dir_ / "manifest.json";
  if (fs::exists(manifest)) {
    std::ifstream in(manifest);
    json m;
    try {
      m = json::parse(in);
    } catch (const std::exception& e) {
      throw InputError(fmt::format("{}: unreadable sweep manifest ({}); remove the folder to start afresh",
                                   manifest.string(), e.what()));
    }
    if (m.value("recipe_hash", "") != recipe_hash || m.value("run_count", std::size_t{0}) != run_count) {
      throw InputError(fmt::format("{}: this folder holds runs of another sweep (recipe {}), not of recipe {}",
                                   dir_.string(), m.value("recipe_hash", "?"), recipe_hash));
    }
  } else {
    write_text_atomically(manifest, json{{"recipe_hash", recipe_hash}, {"run_count", run_count}}.dump(2) + "\n");
  }
}

fs::path RunStore::file_for(std::size_t index) const { return dir_ / fmt::format("run_{:06}.json", index); }

fs::path RunStore::claim_for(std::size_t index) const { return dir_ / fmt::format("run_{:06}.claim", index); }

std::optional<RunClaim> RunStore::try_claim(std::size_t index) const {
  if (has(index)) return std::nullopt;
  auto claim = FileLock::try_acquire(claim_for(index), FileLock::Mode::exclusive);
  if (claim && has(index)) return std::nullopt;  // finished by another between the two looks
  return claim;
}

std::optional<RunClaim> RunStore::wait_claim(std::size_t index) const {
  if (has(index)) return std::nullopt;
  RunClaim claim = FileLock::acquire(claim_for(index), FileLock::Mode::exclusive);
  if (has(index)) return std::nullopt;
  return claim;
}

bool RunStore::remove_if_last() {
  if (!member_ || !member_->try_upgrade()) {
    member_.reset();
    return false;
  }
  std::error_code ec;
  fs::remove_all(dir_, ec);  // the lock file goes with it; a joiner waiting on it takes a new one
  member_.reset();
  return !ec;
}

bool RunStore::has(std::size_t index) const { return fs::exists(file_for(index)); }

std::optional<RunRecord> RunStore::load(std::size_t index) const {
  const fs::path f = file_for(index);
  std::ifstream in(f);
  if (!in) return std::nullopt;
  json j;
  try {
    j = json::parse(in);
  } catch (const std::exception&) {
    return std::nullopt;  // cannot happen with atomic writes; treat as not finished
  }
  RunRecord r;
  r.index = j.at("index").get<std::size_t>();
  r.ok = j.at("ok").get<bool>();
  r.failure_reason = j.value("failure_reason", "");
  r.seed = j.at("seed").get<std::uint64_t>();
  auto num = [&](const char* k) { return j.at(k).is_null() ? std::nan("") : j.at(k).get<double>(); };
  r.mean_cut_depth_m = num("mean_cut_depth_m");
  r.mean_cut_depth_stderr_m = num("mean_cut_depth_stderr_m");
  r.mean_horizontal_force_N_per_m = num("mean_horizontal_force_N_per_m");
  r.mean_horizontal_force_stderr_N_per_m = num("mean_horizontal_force_stderr_N_per_m");
  auto num_or_nan = [&](const char* k) { return j.contains(k) ? num(k) : std::nan(""); };
  r.mean_thrust_N_per_m = num_or_nan("mean_thrust_N_per_m");
  r.mean_thrust_stderr_N_per_m = num_or_nan("mean_thrust_stderr_N_per_m");
  r.cracks_tensile = j.at("cracks_tensile").get<std::int64_t>();
  r.cracks_shear = j.at("cracks_shear").get<std::int64_t>();
  r.wall_seconds = num("wall_seconds");
  r.particle_steps_per_second = j.contains("particle_steps_per_second") ? num("particle_steps_per_second") : 0.0;
  return r;
}

void RunStore::save(const RunRecord& r) const {
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  // Doubles are written with full round-trip precision by nlohmann-json, so a resumed sweep
  // assembles exactly the table an uninterrupted one would.
  const json j = {{"index", r.index},
                  {"ok", r.ok},
                  {"failure_reason", r.failure_reason},
                  {"seed", r.seed},
                  {"mean_cut_depth_m", num(r.mean_cut_depth_m)},
                  {"mean_cut_depth_stderr_m", num(r.mean_cut_depth_stderr_m)},
                  {"mean_horizontal_force_N_per_m", num(r.mean_horizontal_force_N_per_m)},
                  {"mean_horizontal_force_stderr_N_per_m", num(r.mean_horizontal_force_stderr_N_per_m)},
                  {"mean_thrust_N_per_m", num(r.mean_thrust_N_per_m)},
                  {"mean_thrust_stderr_N_per_m", num(r.mean_thrust_stderr_N_per_m)},
                  {"cracks_tensile", r.cracks_tensile},
                  {"cracks_shear", r.cracks_shear},
                  {"wall_seconds", num(r.wall_seconds)},
                  {"particle_steps_per_second", num(r.particle_steps_per_second)}};
  write_text_atomically(file_for(r.index), j.dump(1) + "\n");
}

std::size_t RunStore::finished_count() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < run_count_; ++i) n += has(i) ? 1 : 0;
  return n;
}

}  // namespace drillsim::dem
