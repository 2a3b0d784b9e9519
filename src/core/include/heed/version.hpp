#pragma once
#include <string_view>

namespace heed {
inline constexpr std::string_view kVersion = "0.1.0";
}
