#pragma once
// The advice grammar (Boost.Spirit X3). Included by advice.cpp only.
//
// It reads a normalised sentence (see front.hpp: lower case, single spaces, ',' and ';'
// as separate tokens, final punctuation and soft markers removed). The fixed words come
// from lexicon.hpp; the assembly's colours and part names from the run-time symbol tables
// in the context (ParseState::symbols), so that a new assembly file needs no recompiling.
// docs/grammar.md has the EBNF.
#include <boost/fusion/include/at_c.hpp>
#include <boost/spirit/home/x3.hpp>

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "advice.hpp"
#include "ast.hpp"
#include "ast_adapted.hpp"
#include "config.hpp"
#include "lexicon.hpp"

namespace heed::grammar::parser {

using boost::fusion::at_c;
using x3::lit;
using x3::omit;

// ---- lexical helpers ------------------------------------------------------------------

constexpr bool is_word_char(char ch) {
  const auto c = static_cast<unsigned char>(ch);
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '\'' ||
         c == '-' || c == '_' || c >= 0x80;
}

struct word_char_parser : x3::char_parser<word_char_parser> {
  using attribute_type = char;
  static bool const has_attribute = true;
  template <class Char, class Context>
  bool test(Char ch, Context const&) const {
    return is_word_char(static_cast<char>(ch));
  }
};
word_char_parser const wc{};

/// A whole word (or fixed phrase): not a prefix of a longer word.
inline auto kw(char const* s) { return x3::lexeme[lit(s) >> !wc]; }

/// The byte offset of the next token (after skipping spaces).
struct offset_parser : x3::parser<offset_parser> {
  using attribute_type = std::size_t;
  static bool const has_attribute = true;
  bool skip = true;
  template <class It, class Ctx, class RCtx, class Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    if (skip) x3::skip_over(first, last, ctx);
    x3::traits::move_to(static_cast<std::size_t>(first - x3::get<state_tag>(ctx).begin), attr);
    return true;
  }
};
offset_parser const begin_offset{{}, true};
offset_parser const end_offset{{}, false};

/// A colour (Which == 0) or a noun (Which == 1) of the loaded assembly.
template <int Which>
struct vocabulary_parser : x3::parser<vocabulary_parser<Which>> {
  using attribute_type = std::conditional_t<Which == 0, int, ast::Noun>;
  static bool const has_attribute = true;
  template <class It, class Ctx, class RCtx, class Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    It const save = first;
    x3::skip_over(first, last, ctx);
    CompiledSymbols const& syms = *x3::get<state_tag>(ctx).symbols;
    It it = first;
    auto const* value = [&] {
      if constexpr (Which == 0) return syms.colours.prefix_find(it, last);
      else return syms.nouns.prefix_find(it, last);
    }();
    if (value == nullptr || (it != last && is_word_char(*it))) {
      first = save;
      return false;
    }
    x3::traits::move_to(*value, attr);
    first = it;
    return true;
  }
};
vocabulary_parser<0> const colour{};
vocabulary_parser<1> const noun{};

template <class T, std::size_t N>
x3::symbols<T> table(std::pair<std::string_view, T> const (&words)[N]) {
  x3::symbols<T> s;
  for (auto const& [w, v] : words) s.add(std::string(w), v);
  return s;
}
template <std::size_t N>
x3::symbols<int> table(std::string_view const (&words)[N]) {
  x3::symbols<int> s;
  for (auto const& w : words) s.add(std::string(w), 0);
  return s;
}

x3::symbols<ast::Det> const det_table = table(lexicon::kDeterminers);
x3::symbols<unsigned> const number_table = table(lexicon::kNumbers);
x3::symbols<ast::Rel> const rel_table = table(lexicon::kRelations);
x3::symbols<Action> const action_verb_table = table(lexicon::kActionVerbs);
x3::symbols<Action> const gerund_table = table(lexicon::kActionGerunds);
x3::symbols<int> const neg_table = table(lexicon::kNegations);
x3::symbols<int> const filler_table = table(lexicon::kFillers);
x3::symbols<int> const then_table = table(lexicon::kThen);

auto const det = x3::lexeme[det_table >> !wc];
auto const number = x3::lexeme[number_table >> !wc] | x3::lexeme[x3::uint_ >> !wc];
auto const rel = x3::lexeme[rel_table >> !wc];
auto const action_verb = x3::lexeme[action_verb_table >> !wc];
auto const gerund = x3::lexeme[gerund_table >> !wc];
auto const neg = omit[x3::lexeme[neg_table >> !wc]];
auto const filler = omit[x3::lexeme[filler_table >> !wc]];
auto const end_filler = kw("please") | kw("thanks") | (kw("thank") >> kw("you")) | kw("always");
auto const then_word = omit[x3::lexeme[then_table >> !wc]];

// ---- rules ----------------------------------------------------------------------------

struct ref_class;
struct plain_ref_class;
struct pronoun_ref_class;
struct lhs_class;
struct rhs_class;
struct precedence_class;
struct fronted_class;
struct edge_class;
struct chain_class;
struct any_order_class;
struct action_class;
struct between_class;
struct same_class;
struct follow_up_class;
struct clause_class;
struct order_class;
struct anchor_class;

x3::rule<ref_class, ast::Ref> const ref = "a part";
x3::rule<plain_ref_class, ast::Ref, true> const plain_ref = "a part";
x3::rule<pronoun_ref_class, ast::Ref> const pronoun_ref = "a part";
x3::rule<lhs_class, ast::RefList> const lhs_list = "a part";
x3::rule<rhs_class, ast::RefList> const rhs_list = "a part";
x3::rule<anchor_class, ast::RefList> const anchor_list = "a part";
x3::rule<precedence_class, ast::Precedence> const precedence = "precedence";
x3::rule<fronted_class, ast::Fronted> const fronted = "fronted precedence";
x3::rule<edge_class, ast::Edge> const edge = "first or last";
x3::rule<chain_class, ast::Chain> const chain = "chain";
x3::rule<any_order_class, ast::AnyOrder> const any_order = "any order";
x3::rule<action_class, ast::ActionOrder> const action_order = "action order";
x3::rule<between_class, ast::Between> const between = "between";
x3::rule<same_class, ast::Same> const same = "the same for";
x3::rule<follow_up_class, ast::FollowUp> const follow_up = "a follow-up";
x3::rule<clause_class, ast::Clause> const clause =
    "advice (such as 'X before Y', 'start with X', 'X then Y' or 'X last')";
x3::rule<order_class> const order_ = "'order'";
sentence_type const sentence = "advice (such as 'X before Y', 'start with X', 'X then Y' or 'X last')";

auto const list_sep = (lit(',') >> -kw("and")) | kw("and") | kw("or");
/// What may follow a subject: a reference list ends before it.
auto const stop = rel | neg | kw("first") | kw("last") | kw("in") | kw("at") | then_word | kw("until") |
                  kw("anyorder") | kw("between") | kw("except");
auto const colour_list = colour >> *(list_sep >> colour >> !stop);
/// "^top": an instance adjective, marked by normalisation.
auto const adjective = x3::lexeme[lit('^') >> +wc];

auto const check_ref = [](auto& ctx) {
  ast::Ref const& r = x3::_attr(ctx);
  x3::_pass(ctx) = !r.colours.empty() || r.noun.kind != ast::kNone || r.det == ast::Det::Other ||
                  r.det == ast::Det::AllOther || (!r.adjective.empty() && r.noun.kind != ast::kNone);
  if (x3::_pass(ctx)) x3::_val(ctx) = r;
};
auto const plain_ref_def = (begin_offset >> (det | x3::attr(ast::Det::None)) >> (number | x3::attr(0u)) >>
                            (adjective | x3::attr(std::string())) >> (colour_list | x3::attr(std::vector<int>())) >>
                            (noun | x3::attr(ast::Noun{})) >> end_offset)[check_ref];
auto const singular_pronoun = kw("it") | kw("that") | kw("this") | kw("itself");
auto const plural_pronoun = kw("them") | kw("both") | kw("each");
auto const make_pronoun = [](int which) {
  return [which](auto& ctx) {
    auto& a = x3::_attr(ctx);
    ast::Ref r;
    r.begin = at_c<0>(a);
    r.end = at_c<1>(a);
    r.pronoun = which;
    x3::_val(ctx) = r;
  };
};
auto const pronoun_ref_def = (begin_offset >> omit[singular_pronoun] >> end_offset)[make_pronoun(1)] |
                             (begin_offset >> omit[plural_pronoun] >> end_offset)[make_pronoun(2)];
auto const ref_def = plain_ref | pronoun_ref;
auto const mark_excluded = [](auto& ctx) {
  for (auto r : x3::_attr(ctx)) {
    r.excluded = true;
    x3::_val(ctx).push_back(r);
  }
};
auto const append_refs = [](auto& ctx) {
  for (auto const& r : x3::_attr(ctx)) x3::_val(ctx).push_back(r);
};
struct lhs_refs_class;
struct rhs_refs_class;
struct except_refs_class;
x3::rule<lhs_refs_class, ast::RefList> const lhs_refs = "a part";
x3::rule<rhs_refs_class, ast::RefList> const rhs_refs = "a part";
x3::rule<except_refs_class, ast::RefList> const except_refs = "a part";
auto const lhs_refs_def = ref % list_sep;
auto const rhs_refs_def = ref >> *(list_sep >> ref >> !stop);
auto const except_refs_def = kw("except") > lhs_refs;  // a named rule: its name is what the message says
auto const lhs_list_def = lhs_refs[append_refs] >> *(except_refs[mark_excluded]);
auto const rhs_list_def = rhs_refs[append_refs] >> *(except_refs[mark_excluded]);

auto const mid = x3::matches[neg] >> omit[*kw("anyorder")];
auto const precedence_def = (x3::matches[neg] >> lhs_list >> -lit(',') >> mid >> rel) > rhs_list;
/// The anchor of a fronted clause ends at its comma: "After the shaft, (place) the lever".
auto const anchor_list_def = ref % (kw("and") | kw("or"));
/// "after X, Y first" is Y before every other part; "after X, Y first, then Z" only orders the
/// parts it lists (a chain), as "Y first, then Z" does.
auto const first_then = kw("first") >> &(-lit(',') >> -kw("and") >> then_word);
auto const fronted_def = (((x3::matches[neg] >> rel > anchor_list) >> -lit(',') >> omit[*kw("anyorder")]) > lhs_list) >>
                         x3::matches[!first_then >> kw("first")] >> omit[-kw("first")];

auto const start_word = kw("start") | kw("begin") | kw("starting") | kw("beginning") | kw("starts") | kw("begins");
auto const end_word = kw("end") | kw("finish") | kw("ending") | kw("finishing") | kw("ends") | kw("finishes");
auto const order__def = kw("order");
auto const at_start = kw("first") | (kw("at") >> kw("the") >> (kw("start") | kw("beginning")));
auto const at_end = kw("last") | (kw("at") >> kw("the") >> -kw("very") >> kw("end"));

auto const make_edge = [](bool last) {
  return [last](auto& ctx) {
    x3::_val(ctx).last = last;
    x3::_val(ctx).refs = x3::_attr(ctx);
  };
};
auto const clause_end = &(lit(',') | lit(';') | kw("and") | kw("but") | kw("then") | end_filler | x3::eoi);
auto const the_first = kw("the") >> kw("first") >> omit[-noun];
auto const the_last = kw("the") >> kw("last") >> omit[-noun];
auto const edge_def =
    ((start_word >> -kw("with")) > rhs_list)[make_edge(false)] |
    ((end_word >> -kw("with")) > rhs_list)[make_edge(true)] |
    (the_first >> rhs_list >> clause_end)[make_edge(false)] |
    (the_last >> rhs_list >> clause_end)[make_edge(true)] |
    (lhs_list >> the_first >> clause_end)[make_edge(false)] |
    (lhs_list >> the_last >> clause_end)[make_edge(true)] |
    (lhs_list >> at_start)[make_edge(false)] |
    (lhs_list >> at_end)[make_edge(true)] |
    // "last the trap and the pipe, trap then pipe": the list ends before a part that a "then"
    // follows (rhs_list), as after "start with"
    (kw("first") >> -lit(',') >> rhs_list >> omit[-kw("first")])[make_edge(false)] |
    (kw("last") >> -lit(',') >> rhs_list >> omit[-kw("last")])[make_edge(true)];

/// "X then Y"; a "next" that ends its clause ("start with the housing, bearings next") says
/// what comes next itself and separates nothing.
auto const then_sep = (-lit(',') >> -kw("and") >> then_word >> !(lit(',') | lit(';') | x3::eoi)) |
                      (-lit(',') >> kw("and") >> kw("after") >> &ref);
auto const make_chain = [](bool pinned) {
  return [pinned](auto& ctx) {
    auto& a = x3::_attr(ctx);
    ast::Chain& c = x3::_val(ctx);
    c.pinned_start = pinned;
    c.items.clear();
    c.items.push_back(at_c<0>(a));
    for (auto& item : at_c<1>(a)) c.items.push_back(item);
  };
};
auto const make_listed = [](auto& ctx) {
  ast::Chain& c = x3::_val(ctx);
  c.listed = true;
  c.items.clear();
  for (auto const& r : x3::_attr(ctx)) c.items.push_back({r});
};
auto const in_that_order = (kw("in") >> (kw("that") | kw("this") | (kw("the") >> (kw("given") | kw("same"))))) > order_;
auto const chain_def =
    (start_word >> -kw("with") >> lhs_list >> +(then_sep > rhs_list) >> clause_end)[make_chain(true)] |
    (kw("first") >> lhs_list >> +(then_sep > rhs_list) >> clause_end)[make_chain(false)] |
    (lhs_list >> kw("first") >> +(then_sep > rhs_list) >> clause_end)[make_chain(false)] |
    (lhs_list >> +(then_sep > rhs_list) >> clause_end)[make_chain(false)] |
    (lhs_list >> in_that_order)[make_listed];

auto const make_any = [](auto& ctx) { x3::_val(ctx).refs = x3::_attr(ctx); };
auto const any_order_def =
    (lhs_list >> -lit(',') >> kw("anyorder") >> omit[*(kw("anyorder") | lit(',') | kw("first") | kw("last"))] >>
     omit[-lhs_list] >> omit[*(kw("anyorder") | kw("first") | kw("last"))])[make_any] |
    (kw("anyorder") >> omit[*(kw("anyorder") | lit(','))] >> lhs_list >> omit[*(kw("anyorder") | kw("first") | kw("last"))])[make_any] |
    (omit[rel] >> lhs_list >> -lit(',') >> kw("anyorder"))[make_any];

auto const pronoun = kw("it") | kw("them") | kw("each") >> -noun | kw("every") >> noun;
auto const action_order_def = x3::matches[neg] >> action_verb >> (lhs_list | x3::attr(ast::RefList())) >> rel >>
                              (gerund | action_verb) >> omit[-pronoun];

auto const make_between = [](auto& ctx) {
  auto& a = x3::_attr(ctx);
  ast::Between& b = x3::_val(ctx);
  b.subject = at_c<0>(a);
  b.after = {at_c<1>(a)};
  b.before = {at_c<2>(a)};
};
auto const make_between_fronted = [](auto& ctx) {
  auto& a = x3::_attr(ctx);
  ast::Between& b = x3::_val(ctx);
  b.after = {at_c<0>(a)};
  b.before = {at_c<1>(a)};
  b.subject = at_c<2>(a);
};
auto const between_def = (lhs_list >> kw("between") >> ref >> kw("and") >> ref)[make_between] |
                         (kw("between") >> ref >> kw("and") >> ref >> -lit(',') >> lhs_list)[make_between_fronted];
auto const make_refs = [](auto& ctx) { x3::_val(ctx).refs = x3::_attr(ctx); };
auto const same_def = (kw("same") >> -lit(',') >> rhs_list)[make_refs] | (lhs_list >> kw("same"))[make_refs];
auto const follow_up_def = (then_word >> -lit(',') >> rhs_list >> clause_end)[make_refs] |
                           (lhs_list >> then_word >> clause_end)[make_refs];

/// Wraps a clause alternative: parses its body and records where the clause is.
template <class T, class Subject>
struct body_parser : x3::unary_parser<Subject, body_parser<T, Subject>> {
  using base_type = x3::unary_parser<Subject, body_parser<T, Subject>>;
  using attribute_type = ast::Clause;
  static bool const has_attribute = true;
  constexpr body_parser(Subject const& s) : base_type(s) {}
  template <class It, class Ctx, class RCtx, class Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx& rctx, Attr& attr) const {
    x3::skip_over(first, last, ctx);
    It const start = first;
    T value{};
    if (!this->subject.parse(first, last, ctx, rctx, value)) {
      first = start;
      return false;
    }
    auto const& st = x3::get<state_tag>(ctx);
    ast::Clause c;
    c.begin = static_cast<std::size_t>(start - st.begin);
    c.end = static_cast<std::size_t>(first - st.begin);
    c.body = std::move(value);
    attr = std::move(c);
    return true;
  }
};
template <class T, class Subject>
body_parser<T, Subject> body(Subject const& s) {
  return {s};
}

auto const clause_core = body<ast::ActionOrder>(action_order) | body<ast::Between>(between) | body<ast::Chain>(chain) |
                         body<ast::AnyOrder>(any_order) | body<ast::Same>(same) | body<ast::Edge>(edge) |
                         body<ast::Fronted>(fronted) | body<ast::Precedence>(precedence);
/// "then the lever" alone follows on from what came before; "then" before a whole clause
/// only separates it.
auto const clause_def = body<ast::FollowUp>(follow_up) | (omit[-(then_word >> -lit(','))] >> clause_core);

auto const clause_sep = lit(';') >> -kw("and") | lit(',') >> -kw("and") >> -kw("also") | kw("and") >> -kw("also") |
                        kw("but") >> -kw("also") | &then_word;
auto const trailing = omit[*(end_filler | lit(','))] >> x3::eoi;
auto const sentence_def = omit[*(filler | lit(','))] >> clause >> *((clause_sep >> !trailing) > clause) >>
                          omit[*(end_filler | lit(','))];

BOOST_SPIRIT_DEFINE(ref, plain_ref, pronoun_ref, lhs_refs, rhs_refs, except_refs, lhs_list, rhs_list, anchor_list, precedence, fronted, edge, chain,
                    any_order, action_order, between, same, follow_up, clause, order_, sentence)

/// The outermost rule records the first expectation failure instead of printing it.
struct sentence_class {
  template <class It, class Exception, class Context>
  x3::error_handler_result on_error(It&, It const&, Exception const& x, Context const& ctx) {
    ParseState& st = x3::get<state_tag>(ctx);
    if (!st.failed) {
      st.failed = true;
      st.error_offset = static_cast<std::size_t>(x.where() - st.begin);
      st.expected = x.which();
    }
    return x3::error_handler_result::fail;
  }
};

}  // namespace heed::grammar::parser
