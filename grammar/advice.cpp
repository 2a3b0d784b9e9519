// The one translation unit that instantiates the Spirit X3 advice grammar, and the front
// functions that need X3 types: building the symbol tables and running the parser.
#include "advice_def.hpp"

#include <fmt/format.h>

#include <memory>

#include "front.hpp"

namespace heed::grammar {

namespace parser {
BOOST_SPIRIT_INSTANTIATE(sentence_type, iterator_type, context_type)
}  // namespace parser

parser::sentence_type const& sentence_rule() { return parser::sentence; }

std::shared_ptr<const CompiledSymbols> compile_symbols(const Vocabulary& v) {
  auto s = std::make_shared<CompiledSymbols>();
  for (std::size_t i = 0; i < v.colours.size(); ++i) s->colours.add(v.colours[i], static_cast<int>(i));
  for (const auto& [word, n] : v.nouns) s->nouns.add(word, n);
  return s;
}

namespace {

std::string found_text(const Normalised& n, std::size_t offset) {
  if (offset >= n.text.size()) return "the end of the sentence";
  std::size_t end = offset;
  if (n.text[end] == ',' || n.text[end] == ';') return fmt::format("'{}'", n.text[end]);
  while (end < n.text.size() && n.text[end] != ' ') ++end;
  // The worker's own words, not the canonical ones ("close it up with", not "end").
  const std::string said = n.original_slice(offset, end);
  return fmt::format("'{}'", said.empty() ? n.text.substr(offset, end - offset) : said);
}

int word_width(const Normalised& n, std::size_t offset) {
  if (offset >= n.text.size()) return 1;
  std::size_t end = offset;
  while (end < n.text.size() && n.text[end] != ' ') ++end;
  return std::max(1, n.column_at(end) - n.column_at(offset));
}

}  // namespace

Expected<ast::Sentence> parse_advice(const Normalised& n, const Vocabulary& v) {
  namespace x3 = boost::spirit::x3;
  parser::ParseState st;
  st.symbols = v.symbols.get();
  st.begin = n.text.begin();
  auto first = n.text.cbegin();
  const auto last = n.text.cend();
  std::vector<ast::Clause> clauses;
  const bool ok =
      x3::phrase_parse(first, last, x3::with<parser::state_tag>(st)[parser::sentence], x3::ascii::space, clauses);
  if (st.failed) {
    while (st.error_offset < n.text.size() && n.text[st.error_offset] == ' ') ++st.error_offset;
    // "a part", with an example in this assembly's words (the grammar's rules are the same
    // for every assembly; "the red peg" is no part of the gearbox).
    std::string expected = st.expected;
    if (expected == "a part" && !v.example_part.empty())
      expected = v.example_colour.empty() ? fmt::format("a part (such as '{}')", v.example_part)
                                          : fmt::format("a part (such as '{}' or '{}')", v.example_part, v.example_colour);
    return point_at(n.original, n.column_at(st.error_offset), word_width(n, st.error_offset),
                    fmt::format("expected {} at column {}, found {}", expected, n.column_at(st.error_offset),
                                found_text(n, st.error_offset)));
  }
  if (!ok) {
    // Nothing of it parsed: the whole line is what was not understood, not its first word.
    return point_at(n.original, 1, std::max(1, detail::display_cells(n.original)),
                    "could not understand this as advice; " + v.example_hint);
  }
  // End of input after a successful parse.
  x3::skip_over(first, last, x3::unused);
  while (first != last && *first == ' ') ++first;
  if (first != last) {
    const auto offset = static_cast<std::size_t>(first - n.text.begin());
    return point_at(n.original, n.column_at(offset), word_width(n, offset),
                    fmt::format("expected ',', 'and' or the end of the sentence at column {}, found {}",
                                n.column_at(offset), found_text(n, offset)));
  }
  return ast::Sentence{std::move(clauses)};
}

}  // namespace heed::grammar
