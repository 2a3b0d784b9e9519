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

/// A collective name ([[group]] in the file): "the fasteners", "the electronics". It always
/// means every part it lists, in the singular too; its parts may be of several kinds.
struct Group {
  std::string name;                   ///< e.g. "fasteners"
  std::vector<std::string> synonyms;  ///< other names of the same group, e.g. "hardware"
  std::vector<PartIndex> parts;       ///< in file order, at least one, no repeats
};

/// A physical precedence relation: `before` must be finished before `after` can be.
struct Precedence {
  PartIndex before = 0;
  PartIndex after = 0;
  bool operator==(const Precedence&) const = default;
};

/// What a part costs beyond its recipe (docs/assemblies.md, "Costs"): the tool or gripper it
/// needs, where its feeder is, and how likely its insertion fails (a failed Assemble is repeated).
struct PartCost {
  std::uint16_t tool = 0;           ///< index into Costs::tools
  std::array<double, 2> feeder{};   ///< feeder position, metres
  double failure = 0.0;             ///< probability that one Assemble of the part fails, in [0, 0.9]
};

/// The optional cost model of an assembly: seconds per primitive action, the time of a tool
/// change, the travel speed between feeders. Without a [costs] table `present` is false and
/// every sequence costs the same (one unit per primitive action), as before costs existed.
struct Costs {
  bool present = false;
  std::array<double, kActionCount> duration{1.0, 1.0, 1.0, 1.0, 1.0};  ///< seconds, per Action
  double tool_change = 0.0;         ///< seconds to change from one tool to another
  double speed = 0.0;               ///< metres per second between feeders; 0: no travel time
  std::array<double, 2> home{};     ///< where the arm starts, metres
  /// The true durations of a simulated cell differ from these estimates by up to this share:
  /// each run draws its own (docs/learning.md, "Costs"); 0: the estimates are exact.
  double noise = 0.0;
  std::vector<std::string> tools;   ///< tool names, in order of first use; index 0 is the default tool
  std::vector<PartCost> parts;      ///< one per part when present
};

struct Assembly {
  std::string name;
  std::string description;
  std::string source;  ///< file name or "builtin:NAME"
  std::vector<Part> parts;
  std::vector<Precedence> physical;              ///< pairwise, already expanded
  std::vector<PartIndex> reference;              ///< fully constrained order, may be empty
  Costs costs;                                   ///< optional ([costs] and the parts' cost fields)
  std::vector<Group> groups;                     ///< optional collective names ([[group]])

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
/// `spec` is a built-in name or a file path; a built-in name wins when no such file exists,
/// and an installed heed also finds NAME or NAME.toml in share/heed/assemblies (data_dir.hpp).
Expected<Assembly> load_assembly(const std::string& spec);
/// Renders an assembly back to TOML (the inverse of parse_assembly).
std::string to_toml(const Assembly& a);

}  // namespace heed
