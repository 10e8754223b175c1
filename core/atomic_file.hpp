#pragma once
// Crash-safe output: every file drillsim writes is written under a temporary name in the same
// folder and renamed over the final name only once complete (rename is atomic on POSIX), so a
// crash, a kill or a full disk leaves either the old file or the new one, never half of one.
#include <filesystem>
#include <functional>
#include <string>

namespace drillsim {

/// The temporary name used while `final_path` is being written ("name.tmp-<pid>").
std::filesystem::path temporary_name_for(const std::filesystem::path& final_path);

/// Calls `write(tmp)` to produce the file under a temporary name, flushes it to disk, then
/// renames it to `final_path`. If `write` throws, the temporary file is removed and the
/// exception passed on; `final_path` is untouched.
void write_atomically(const std::filesystem::path& final_path,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

/// Writes `text` to `final_path` atomically.
void write_text_atomically(const std::filesystem::path& final_path, const std::string& text);

}  // namespace drillsim
