#include "heed/version.hpp"

#include <fmt/format.h>

namespace heed {

std::string version_line() { return fmt::format("heed {} (commit {})", kVersion, build_commit()); }

}  // namespace heed
