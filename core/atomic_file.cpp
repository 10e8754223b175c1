#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "core/error.hpp"

namespace drillsim {
namespace fs = std::filesystem;

fs::path temporary_name_for(const fs::path& final_path) {
  return final_path.parent_path() / fmt::format(".{}.tmp-{}", final_path.filename().string(), ::getpid());
}

namespace {
void sync_file(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}
}  // namespace

void write_atomically(const fs::path& final_path, const std::function<void(const fs::path& tmp)>& write) {
  if (!final_path.parent_path().empty()) fs::create_directories(final_path.parent_path());
  const fs::path tmp = temporary_name_for(final_path);
  try {
    write(tmp);
    sync_file(tmp);
    std::error_code ec;
    fs::rename(tmp, final_path, ec);
    if (ec) throw std::runtime_error(fmt::format("cannot rename {} to {}: {}", tmp.string(), final_path.string(), ec.message()));
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

void write_text_atomically(const fs::path& final_path, const std::string& text) {
  write_atomically(final_path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("cannot write {} (disk full?)", tmp.string()));
  });
}

}  // namespace drillsim
