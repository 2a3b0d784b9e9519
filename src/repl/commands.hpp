#pragma once
// The REPL's ':' commands in one table, like ninja's tool table: Session::answer()
// dispatches through it, :help lists it, and Tab completion offers its names. A command is
// one member function of Session (defined in session.cpp); the table is in commands.cpp.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "heed/assembly.hpp"

namespace heed {
class Translator;
}

namespace heed::repl {

struct Reply;
struct Session;

/// One command line as typed: ":undo 2" has the name "undo" and the argument "2".
struct CommandCall {
  std::string raw;   ///< the whole input line, as the reply quotes it
  std::string name;  ///< the command name or alias, without ':'
  std::string arg;   ///< the rest of the line, trimmed ("" when none)
};

/// What a command does with the rest of the line.
enum class Takes : std::uint8_t {
  Nothing,   ///< anything after the name is an error that changes nothing
  Optional,  ///< ":undo [N]", ":graph [FILE]"
  Required,  ///< ":why PART": the command says what it needs when it is missing
};

struct Command {
  std::string_view name;
  std::array<std::string_view, 2> aliases;  ///< other names ("" when unused)
  std::string_view usage;                   ///< as :help shows it: ":why PART"
  std::string_view help;                    ///< one line for :help
  Takes takes;
  /// Answers the call; gets the reply with "input", "ok" and "command" already filled in.
  Reply (Session::*run)(const CommandCall& call, Reply reply);
};

/// Every command, in the order :help lists them.
std::span<const Command> commands();

/// The command with this name or alias, or nullptr.
const Command* find_command(std::string_view name);

/// The error for a name that is no command: with the closest command name (at most two
/// edits away) as a suggestion when there is one.
std::string unknown_command(std::string_view name);

/// The commands part of :help: the usage and help line of every command in the table, two
/// to a line where they fit, then how --db keeps a session.
std::string commands_help();

/// What Tab completes on this assembly, sorted and unique: every command name and alias
/// with its ':', every word the grammar reads (Translator::known_words()) and the part ids.
std::vector<std::string> completion_words(const Assembly& assembly, const Translator& translator);

/// The words of the sorted `words` that start with `prefix`, in order (Tab's candidates).
std::vector<std::string> complete(const std::vector<std::string>& words, std::string_view prefix);

/// What Tab completes after `:why `: the part ids, and the part names and synonyms only one
/// part has, in lower case (a name of several parts does not name one), sorted and unique.
std::vector<std::string> part_words(const Assembly& assembly);
/// Tab's candidates for `prefix` where the line before it is `before`: the part words
/// after `:why`, everything else elsewhere.
std::vector<std::string> complete_in_line(const std::vector<std::string>& words, const std::vector<std::string>& parts,
                                          std::string_view before, std::string_view prefix);

}  // namespace heed::repl
