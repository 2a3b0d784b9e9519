#pragma once
// The fixed English words of the advice grammar, in one place: the Spirit grammar builds its
// symbol tables from these lists, and the front checks every word of a sentence against them
// (and the assembly's vocabulary) to report unknown words with suggestions. No Spirit here.
#include <array>
#include <string_view>
#include <utility>

#include "ast.hpp"
#include "heed/assembly.hpp"

namespace heed::grammar::lexicon {

using ast::Det;
using ast::Rel;

inline constexpr std::pair<std::string_view, Det> kDeterminers[] = {
    {"a", Det::A},          {"an", Det::A},           {"one", Det::A},
    {"the", Det::The},      {"this", Det::The},       {"that", Det::The},
    {"all", Det::All},      {"all the", Det::All},    {"all of the", Det::All},
    {"every", Det::All},    {"each", Det::All},       {"each of the", Det::All},
    {"these", Det::All},    {"those", Det::All},
    {"both", Det::Both},    {"both the", Det::Both},  {"both of the", Det::Both},
    {"the other", Det::Other},   {"the remaining", Det::Other}, {"other", Det::Other},
    {"remaining", Det::Other},   {"every other", Det::AllOther}, {"all other", Det::AllOther},
    {"all the other", Det::AllOther}, {"all remaining", Det::AllOther}, {"the rest of the", Det::AllOther},
    {"all the remaining", Det::AllOther},
    {"another", Det::Other},
};

inline constexpr std::pair<std::string_view, unsigned> kNumbers[] = {
    {"two", 2}, {"three", 3}, {"four", 4}, {"five", 5}, {"six", 6},
    {"seven", 7}, {"eight", 8}, {"nine", 9}, {"ten", 10},
};

/// Generic nouns: singular and plural. A word that is also a part name of the loaded
/// assembly (the pyramid's "block") is a part name there.
inline constexpr std::pair<std::string_view, bool> kGenericNouns[] = {
    {"part", false},      {"parts", true},       {"object", false},   {"objects", true},
    {"block", false},     {"blocks", true},      {"piece", false},    {"pieces", true},
    {"component", false}, {"components", true},  {"one", false},      {"ones", true},
    {"item", false},      {"items", true},       {"thing", false},    {"things", true},
    {"element", false},   {"elements", true},
};

inline constexpr std::pair<std::string_view, Rel> kRelations[] = {
    {"before", Rel::Before},     {"ahead of", Rel::Before},    {"prior to", Rel::Before},
    {"precedes", Rel::Before},   {"precede", Rel::Before},     {"earlier than", Rel::Before},
    {"sooner than", Rel::Before},
    {"after", Rel::After},       {"following", Rel::After},    {"follows", Rel::After},
    {"follow", Rel::After},      {"later than", Rel::After},
};

inline constexpr std::string_view kNegations[] = {
    "don't", "dont", "do not", "never", "not", "shouldn't", "should not", "mustn't", "must not",
    "cannot", "can't", "can not", "won't", "doesn't", "does not", "do never",
};

/// Leading (and trailing) fillers with no meaning.
inline constexpr std::string_view kFillers[] = {
    "please", "i think", "i think that", "i believe", "i believe that", "i guess", "i would",
    "i'd", "you should", "you must", "you need to", "you have to", "you can", "we should", "we must",
    "always", "just", "kindly", "ok", "okay", "so", "well", "now", "make sure to", "make sure that",
    "make sure you", "remember to", "try to", "it is best to", "it's best to", "be sure to", "let's",
    "thanks", "thank you", "and", "also",
};

inline constexpr std::string_view kThen[] = {
    "then", "next", "finally", "after that", "afterwards", "lastly", "and finally", "then finally",
};

inline constexpr std::pair<std::string_view, Action> kActionVerbs[] = {
    {"grasp", Action::Grasp},         {"grab", Action::Grasp},          {"pick up", Action::Grasp},
    {"pick", Action::Grasp},          {"transport", Action::Transport}, {"move", Action::Transport},
    {"carry", Action::Transport},     {"bring", Action::Transport},     {"position", Action::Position},
    {"align", Action::Position},      {"orient", Action::Position},     {"assemble", Action::Assemble},
    {"mount", Action::Assemble},      {"insert", Action::Assemble},     {"attach", Action::Assemble},
    {"fit", Action::Assemble},        {"release", Action::Release},     {"let go of", Action::Release},
    {"let go", Action::Release},      {"drop", Action::Release},
};

inline constexpr std::pair<std::string_view, Action> kActionGerunds[] = {
    {"grasping", Action::Grasp},        {"grabbing", Action::Grasp},        {"picking up", Action::Grasp},
    {"picking", Action::Grasp},         {"transporting", Action::Transport}, {"moving", Action::Transport},
    {"carrying", Action::Transport},    {"bringing", Action::Transport},    {"positioning", Action::Position},
    {"aligning", Action::Position},     {"orienting", Action::Position},    {"assembling", Action::Assemble},
    {"mounting", Action::Assemble},     {"inserting", Action::Assemble},    {"attaching", Action::Assemble},
    {"fitting", Action::Assemble},      {"releasing", Action::Release},     {"letting go of", Action::Release},
    {"letting go", Action::Release},    {"dropping", Action::Release},
};

/// Other words that appear literally in the grammar.
inline constexpr std::string_view kOtherWords[] = {
    "start", "begin", "starting", "beginning", "starts", "begins", "end", "finish", "ending",
    "finishing", "ends", "finishes", "with", "by", "first", "last", "at", "in", "any", "order",
    "that", "this", "given", "same", "of", "does", "doesn't", "doesnt", "matter", "matters",
    "important", "irrelevant", "and", "or", "but", "also", "it", "them", "its", "their", "part",
    "is", "the", "end", "start", "beginning", "very", "as", "well", "together", "either",
};

}  // namespace heed::grammar::lexicon
