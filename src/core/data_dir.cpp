#include "heed/data_dir.hpp"

#include <filesystem>
#include <system_error>

#ifndef HEED_DATA_FROM_BIN
#error "HEED_DATA_FROM_BIN (share/heed relative to the binary's directory) comes from src/CMakeLists.txt"
#endif

namespace heed {

namespace fs = std::filesystem;

std::optional<std::string> installed_data_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return std::nullopt;
  const fs::path dir = (exe.parent_path() / HEED_DATA_FROM_BIN).lexically_normal();
  if (!fs::is_directory(dir, ec)) return std::nullopt;
  std::string out = dir.string();
  if (out.ends_with('/')) out.pop_back();
  return out;
}

std::optional<std::string> installed_data_file(std::string_view subdir, std::string_view name, std::string_view ext) {
  if (name.empty() || name.front() == '.' || name.find('/') != std::string_view::npos) return std::nullopt;
  const auto dir = installed_data_dir();
  if (!dir) return std::nullopt;
  std::error_code ec;
  for (const fs::path& candidate : {fs::path(*dir) / subdir / name, fs::path(*dir) / subdir / (std::string(name) + std::string(ext))})
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  return std::nullopt;
}

}  // namespace heed
