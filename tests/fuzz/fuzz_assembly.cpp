// Any bytes as an assembly file: a Diagnostic or an assembly that round-trips, never a crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "heed/assembly.hpp"
#include "heed/constraints.hpp"
#include "heed/counting.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto a = heed::parse_assembly(text, "fuzz.toml");
  if (!a) {
    if (a.error().message.empty()) std::abort();  // every error says what is wrong
    return 0;
  }
  // what loads, writes back to a file that loads to the same assembly
  auto again = heed::parse_assembly(heed::to_toml(*a), "again.toml");
  if (!again || heed::to_toml(*again) != heed::to_toml(*a)) std::abort();
  heed::KnowledgeBase kb(*a);
  heed::CountOptions small;
  small.max_states = 20000;
  const auto c = heed::count_sequences(kb, true, small);
  if (c.exact() && c.digits == "0") std::abort();  // the loader refuses cyclic physics
  return 0;
}
