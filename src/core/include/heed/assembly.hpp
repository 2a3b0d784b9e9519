#pragma once
// The assembly model: parts, their physical precedence, an optional fully constrained
// reference sequence, and per part the recipe of primitive (Therblig) actions.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "heed/diagnostic.hpp"
#include "heed/partset.hpp"

namespace heed {

/// The Therblig subset of the paper (Section 4.1), in the fixed tie-breaking order.
enum class Action : std::uint8_t { Grasp, Transport, Position, Assemble, Release };
inline constexpr std::size_t kActionCount = 5;
inline constexpr std::array<Action, kActionCount> kAllActions = {
    Action::Grasp, Action::Transport, Action::Position, Action::Assemble, Action::Release};

std::string_view to_string(Action a);
/// Case-insensitive; accepts "grasp", "Grasp", "GRASP".
std::optional<Action> parse_action(std::string_view name);
inline std::string_view format_as(Action a) { return to_string(a); }

/// Grasp only when not holding; Transport and Release only when holding (paper, 4.1).
constexpr bool action_allowed(Action a, bool holding) {
  switch (a) {
    case Action::Grasp: return !holding;
    case Action::Transport:
    case Action::Release: return holding;
    case Action::Position:
    case Action::Assemble: return true;
  }
  return false;
}

struct Part {
  std::string id;        ///< stable identifier, e.g. "round_peg1"
  std::string colour;    ///< e.g. "red"
  std::string name;      ///< e.g. "round peg"
  std::string plural;    ///< e.g. "round pegs"
  std::vector<std::string> synonyms;  ///< other singular names, e.g. "plate"
  std::vector<Action> recipe;         ///< the primitive actions that finish this part, in order
  int line = 0;                       ///< where it was declared (0 for generated parts)
};

/// A physical precedence relation: `before` must be finished before `after` can be.
struct Precedence {
  PartIndex before = 0;
  PartIndex after = 0;
  bool operator==(const Precedence&) const = default;
};

struct Assembly {
  std::string name;
  std::string description;
  std::string source;  ///< file name or "builtin:NAME"
  std::vector<Part> parts;
  std::vector<Precedence> physical;              ///< pairwise, already expanded
  std::vector<PartIndex> reference;              ///< fully constrained order, may be empty

  std::size_t size() const { return parts.size(); }
  std::optional<PartIndex> find(std::string_view id) const;
  PartSet all() const { return PartSet::first_n(parts.size()); }
  /// Distinct colours in declaration order.
  std::vector<std::string> colours() const;
};

inline const std::vector<Action>& default_recipe() {
  static const std::vector<Action> r(kAllActions.begin(), kAllActions.end());
  return r;
}

/// Parses an assembly from TOML text; `source` names it in diagnostics.
Expected<Assembly> parse_assembly(std::string_view toml_text, std::string source);
/// Reads and parses a file.
Expected<Assembly> load_assembly_file(const std::string& path);
/// The TOML text of a built-in assembly ("cranfield", "pyramid"), or nullopt.
std::optional<std::string_view> builtin_assembly_text(std::string_view name);
std::vector<std::string> builtin_assembly_names();
/// `spec` is a built-in name or a file path; a built-in name wins when no such file exists.
Expected<Assembly> load_assembly(const std::string& spec);
/// Renders an assembly back to TOML (the inverse of parse_assembly).
std::string to_toml(const Assembly& a);

}  // namespace heed
