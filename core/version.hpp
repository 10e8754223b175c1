#pragma once
// The version and git revision baked into every output file.
#include <string>

namespace drillsim {
std::string version();        // "0.1.0"
std::string git_revision();   // "abc123def456" or "...-dirty"
std::string version_string(); // "drillsim 0.1.0 (abc123def456)"
std::string utc_timestamp();  // "2026-12-13T04:25:00Z"
}  // namespace drillsim
