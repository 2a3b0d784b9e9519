#pragma once
// The assembly loader's check that a vocabulary reads one way only (docs/assemblies.md), in
// constant time per word: for each phrase it keeps the first uses a new use could clash with,
// instead of comparing every use with every earlier one (which made 100,000 synonyms take
// 18.6 s and 200,000 take 44 s: issue 25, item 11).
#include <cstddef>
#include <optional>
#include <string_view>
#include <unordered_map>

namespace heed::detail {

class VocabularyIndex {
 public:
  /// One use of a phrase: a colour, or a noun (a name, plural or synonym) of the parts named
  /// `kind` (parts with the same name are one kind).
  struct Use {
    bool noun;
    bool synonym;
    std::size_t kind;
  };

  /// The first earlier use (by the index it was added with) that `u` clashes with: a colour
  /// and a noun; two nouns of different kinds unless both are synonyms. Otherwise records `u`
  /// as use `index` (indices must increase) and returns nothing.
  std::optional<std::size_t> add(std::string_view phrase, Use u, std::size_t index);

  /// The earlier uses looked at so far: at most four per add, whatever the vocabulary.
  std::size_t probes() const { return probes_; }

 private:
  struct First {
    std::size_t index = kNone;
    std::size_t kind = 0;
  };
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  /// The first uses of one phrase that matter: the first colour, the first noun and the first
  /// noun of another kind than it, and the same two among the nouns that are not synonyms.
  struct Entry {
    std::size_t colour = kNone;
    First noun, plain;
    std::size_t noun_other = kNone, plain_other = kNone;
  };
  /// The first of `first` and `other` whose kind is not `kind`.
  std::size_t other_kind(const First& first, std::size_t other, std::size_t kind);
  static void record(First& first, std::size_t& other, std::size_t kind, std::size_t index);

  std::unordered_map<std::string_view, Entry> by_phrase_;
  std::size_t probes_ = 0;
};

}  // namespace heed::detail
