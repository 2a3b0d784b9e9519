#include "commands.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>

#include "grammar/translator.hpp"
#include "heed/ascii.hpp"
#include "heed/edit_distance.hpp"
#include "session.hpp"

namespace heed::repl {

namespace {

// In the order :help lists them; the handlers are Session's *_command() members.
constexpr Command kCommands[] = {
    {"help", {"h", "?"}, ":help", "this text", Takes::Nothing, &Session::help_command},
    {"plan", {}, ":plan", "the greedy plan, with its actions", Takes::Nothing, &Session::plan_command},
    {"status", {}, ":status", "training statistics", Takes::Nothing, &Session::status_command},
    {"advice", {}, ":advice", "the accepted advice, numbered", Takes::Nothing, &Session::advice_command},
    {"undo", {}, ":undo [N]", "retract the last advice", Takes::Optional, &Session::undo_command},
    {"redo", {}, ":redo", "give again what :undo took", Takes::Nothing, &Session::redo_command},
    {"forget", {}, ":forget N", "retract advice N", Takes::Required, &Session::forget_command},
    {"why", {}, ":why PART", "what places PART there", Takes::Required, &Session::why_command},
    {"graph", {}, ":graph [FILE]", "the precedence graph (FILE: .dot, .svg, .png)", Takes::Optional,
     &Session::graph_command},
    {"count", {}, ":count", "sequences that remain", Takes::Nothing, &Session::count_command},
    {"ask", {}, ":ask", "Heed asks what it most needs", Takes::Nothing, &Session::ask_command},
    {"show", {}, ":show PART...", "a demonstration: every part, in order", Takes::Required, &Session::show_command},
    {"pace", {}, ":pace N", "N training episodes per second (0: full speed)", Takes::Required, &Session::pace_command},
    {"reset", {}, ":reset", "forget all advice", Takes::Nothing, &Session::reset_command},
    {"quit", {"q", "exit"}, ":quit", "leave (Ctrl-D too)", Takes::Nothing, &Session::quit_command},
    {"save", {}, ":save FILE", "copy the session (advice and learned values) into a new file", Takes::Required,
     &Session::save_command},
    {"load", {}, ":load FILE", "replace the session by the one in FILE (same assembly)", Takes::Required,
     &Session::load_command},
};

// :help's two columns: usage and help of one command, then of the next, where they fit.
constexpr std::size_t kUsageWidth = 18;
constexpr std::size_t kHelpWidth = 24;
constexpr std::size_t kSecondUsageWidth = 15;

}  // namespace

std::span<const Command> commands() { return kCommands; }

const Command* find_command(std::string_view name) {
  for (const Command& c : kCommands)
    if (!name.empty() && (c.name == name || std::find(c.aliases.begin(), c.aliases.end(), name) != c.aliases.end()))
      return &c;
  return nullptr;
}

std::string unknown_command(std::string_view name) {
  const Command* best = nullptr;
  std::size_t best_distance = 3;  // at most two edits away
  for (const Command& c : kCommands) {
    const std::size_t d = edit_distance(name, c.name);
    if (d < best_distance) {
      best = &c;
      best_distance = d;
    }
  }
  if (best == nullptr) return fmt::format("unknown command ':{}' (:help lists the commands)", name);
  return fmt::format("unknown command ':{}' (did you mean ':{}'? :help lists the commands)", name, best->name);
}

std::string commands_help() {
  std::string text = "Commands start with ':'\n";
  const std::span<const Command> all = commands();
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Command& c = all[i];
    const bool pair = i + 1 < all.size() && c.usage.size() < kUsageWidth && c.help.size() < kHelpWidth;
    if (!pair) {
      text += fmt::format("  {:<{}}{}\n", c.usage, kUsageWidth, c.help);
      continue;
    }
    const Command& next = all[++i];
    text += fmt::format("  {:<{}}{:<{}}{:<{}}{}\n", c.usage, kUsageWidth, c.help, kHelpWidth, next.usage,
                        kSecondUsageWidth, next.help);
  }
  text +=
      "Started with --db FILE, the session lives in FILE: advice is saved before it is answered,\n"
      "the learned values every few seconds, and the next heed --db FILE goes on from there.\n";
  return text;
}

std::vector<std::string> completion_words(const Assembly& assembly, const Translator& translator) {
  std::vector<std::string> words = translator.known_words();
  for (const Command& c : kCommands) {
    words.push_back(fmt::format(":{}", c.name));
    for (std::string_view alias : c.aliases)
      if (!alias.empty()) words.push_back(fmt::format(":{}", alias));
  }
  for (const auto& p : assembly.parts) words.push_back(p.id);  // :why PART takes the id
  std::sort(words.begin(), words.end());
  words.erase(std::unique(words.begin(), words.end()), words.end());
  return words;
}

std::vector<std::string> complete(const std::vector<std::string>& words, std::string_view prefix) {
  std::vector<std::string> out;
  for (auto it = std::lower_bound(words.begin(), words.end(), prefix); it != words.end() && it->starts_with(prefix); ++it)
    out.push_back(*it);
  return out;
}

std::vector<std::string> part_words(const Assembly& assembly) {
  const auto lower = [](std::string_view v) { return ascii_lower(v); };
  std::map<std::string, int> uses;  // a name counts once per part
  for (const auto& p : assembly.parts) {
    std::vector<std::string> names{lower(p.name)};
    for (const auto& syn : p.synonyms) names.push_back(lower(syn));
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    for (const auto& n : names) ++uses[n];
  }
  std::vector<std::string> out;
  for (const auto& p : assembly.parts) out.push_back(p.id);
  for (const auto& [name, n] : uses)
    if (n == 1 && name.find(' ') == std::string::npos) out.push_back(name);  // Tab completes one word
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::string> complete_in_line(const std::vector<std::string>& words, const std::vector<std::string>& parts,
                                          std::string_view before, std::string_view prefix) {
  while (!before.empty() && before.front() == ' ') before.remove_prefix(1);
  while (!before.empty() && before.back() == ' ') before.remove_suffix(1);
  return complete(before == ":why" ? parts : words, prefix);
}

}  // namespace heed::repl
