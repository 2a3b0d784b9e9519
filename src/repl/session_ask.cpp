// The session's side of asking and watching (issue 23): :ask and its words, the answers to
// a question recorded as advice, :show and "watch: ...". The choice of a question is
// heed/asking.hpp's; the words are ask.hpp's.
#include <fmt/format.h>

#include "heed/count_json.hpp"
#include "cost_report.hpp"
#include "repl/outcome_json.hpp"
#include "session.hpp"

namespace heed::repl {

namespace {

Reply refusal(const std::string& input, const std::string& message, const char* kind) {
  Reply r;
  r.ok = false;
  r.text = message;
  r.json = {{"input", input}, {"ok", false}, {"kind", kind}, {"error", message}};
  r.error = Diagnostic{"", 0, 1, message};
  return r;
}

/// The first direct relation (physics, then advice) that `seq` breaks: "spacer before shaft
/// (the physics)", or nullopt when it breaks none.
std::optional<std::string> broken_by(const KnowledgeBase& kb, const std::vector<PartIndex>& seq) {
  const Assembly& a = kb.assembly();
  std::vector<std::size_t> at(a.size(), 0);
  for (std::size_t i = 0; i < seq.size(); ++i) at[seq[i]] = i;
  for (auto [b, af] : a.physical)
    if (at[b] > at[af])
      return fmt::format("it puts {} before {}, and the physics needs {} first", a.parts[af].id, a.parts[b].id,
                         a.parts[b].id);
  for (const auto& c : kb.constraints())
    if (c.level == Constraint::Level::Part && !c.soft && at[c.before] > at[c.after]) {
      const Advice* adv = kb.find(c.source);
      return fmt::format("it puts {} before {}, against advice {}: \"{}\"", a.parts[c.after].id, a.parts[c.before].id,
                         c.source, adv != nullptr ? adv->text : std::string());
    }
  return std::nullopt;
}

nlohmann::json question_json(const Assembly& a, const PairQuestion& q, const std::string& text) {
  return {{"text", text},
          {"kind", "pair"},
          {"a", a.parts[q.a].id},
          {"b", a.parts[q.b].id},
          {"share", q.share_known ? nlohmann::json(q.share) : nlohmann::json(nullptr)},
          {"exact", q.exact},
          {"candidate", q.candidate},
          {"open_pairs", q.open},
          {"changes_plan", q.changes_plan},
          {"slower_by", q.changes_plan ? nlohmann::json(q.slower_by) : nlohmann::json(nullptr)}};
}

}  // namespace

AskState Session::ask_state() const {
  AskState s;
  s.closure = transitive_closure(kb->predecessors(true, true));
  s.free = kb->free_pairs();
  if (!demos.empty()) {
    s.candidates = common_order(assembly.size(), demos);
    const auto shown = demonstrated_free(assembly.size(), demos);  // both orders shown: both allowed
    for (std::size_t a = 0; a < assembly.size(); ++a) s.free[a] = s.free[a] | shown[a];
  }
  std::size_t free = 0;
  for (const auto* adv : kb->active()) free += adv->free.empty() ? 0 : 1;
  s.free_rate = free_rate_of(free, free + ordered_answers);
  s.matter = matter;
  describe_parts(s, assembly);
  return s;
}

std::string Session::completion_line() const {
  if (!open_pairs(ask_state()).empty()) return {};
  const auto c = counts_to_show();
  return fmt::format("teaching is complete: no pair is left open (the rest may go either way); {} meet the advice",
                     c ? c->both.text() + (c->both.exact() && c->both.approx == 1 ? " sequence" : " sequences")
                       : std::string("the sequences that"));
}

// :ask: the question whose answers split the sequences left most evenly.
Reply Session::ask_command(const CommandCall& /*call*/, Reply r) {
  asking_started = true;
  AskOptions o;  // seeded with 1, as the counts: the question depends only on the advice
  AskState state = ask_state();
  CostModel model;
  AskCosts costs;
  state.costs = ask_costs(*this, model, costs);
  const auto q = choose_question(state, o);
  if (!q) {
    asked.reset();
    asked_set.reset();
    r.text = completion_line();
    r.json["teaching_complete"] = true;
    if (const auto c = counts()) put_count(r.json, "sequences", c->advice);
    return r;
  }
  asked.reset();
  asked_set.reset();
  if (const auto set = choose_set_question(ask_state(), *q)) {
    asked_set = *set;
    const std::string text = set_question_text(assembly, *set);
    r.text = fmt::format("{}\n  (\"no\" frees the {} pairs among them that are still open)", text, set->open);
    nlohmann::json parts = nlohmann::json::array();
    set->parts.for_each([&](std::size_t i) { parts.push_back(assembly.parts[i].id); });
    r.json["question"] = {{"text", text}, {"kind", "set"}, {"parts", parts}, {"open_pairs", set->open}};
    r.json["teaching_complete"] = false;
    return r;
  }
  asked = *q;
  const std::string text = question_text(assembly, *q);
  const std::string share = q->share_known ? fmt::format("{:.0f}% of the sequences left put {} first{}; ", 100 * q->share,
                                                         assembly.parts[q->a].id, q->exact ? "" : ", estimated")
                                           : std::string();
  const std::string plan = q->changes_plan ? fmt::format("; {} first makes the fastest plan {:.1f} s slower",
                                                          assembly.parts[q->slow_first].id, q->slower_by)
                                           : std::string();
  r.text = fmt::format("{}\n  ({}{} pair{} still open{}{})", text, share, q->open, q->open == 1 ? "" : "s",
                       q->candidate ? "; as you showed it" : "", plan);
  r.json["question"] = question_json(assembly, *q, text);
  r.json["teaching_complete"] = false;
  return r;
}

Reply Session::answer_question(const std::string& raw, AnswerWord word) {
  const PairQuestion q = *asked;
  asked.reset();
  const std::string sentence = answer_sentence(assembly, q, word);
  if (word != AnswerWord::Either) {
    ++ordered_answers;
    Translation t;
    t.intent = Intent::Advice;
    t.ok = true;
    t.predicates = {word == AnswerWord::Yes ? Before{q.a, q.b} : Before{q.b, q.a}};
    t.echo = paraphrase(assembly, t.predicates);
    Reply r = take_translation(raw, t, sentence);
    r.json["answer_to"] = question_text(assembly, q);
    return r;
  }
  return record_free(raw, answer_sentence(assembly, q, word), {{q.a, q.b}},
                     fmt::format("{} and {} in either order", name_parts(assembly, PartSet{}.with(q.a)),
                                 name_parts(assembly, PartSet{}.with(q.b))),
                     question_text(assembly, q));
}

Reply Session::answer_set_question(const std::string& raw, AnswerWord word) {
  const SetQuestion q = *asked_set;
  asked_set.reset();
  if (word == AnswerWord::Yes) {
    matter.push_back(q.parts);
    Reply r;
    r.text = "noted: the order among them matters (not advice: :ask narrows down where, a half of them at a time)";
    r.json = {{"input", raw}, {"ok", true}, {"kind", "answer"}, {"note", r.text}, {"answer_to", set_question_text(assembly, q)}};
    return r;
  }
  const AskState s = ask_state();
  std::vector<std::pair<PartIndex, PartIndex>> pairs;
  q.parts.for_each([&](std::size_t a) {
    q.parts.for_each([&](std::size_t b) {
      if (a < b && !s.free[a].contains(b)) pairs.emplace_back(static_cast<PartIndex>(a), static_cast<PartIndex>(b));
    });
  });
  return record_free(raw, set_answer_sentence(assembly, q), pairs, name_parts(assembly, q.parts) + " in any order",
                     set_question_text(assembly, q));
}

Reply Session::record_free(const std::string& raw, const std::string& sentence,
                           std::vector<std::pair<PartIndex, PartIndex>> pairs, const std::string& understood,
                           const std::string& question) {
  const bool was_open = !open_pairs(ask_state()).empty();
  const auto episode = static_cast<std::int64_t>(trainer->snapshot()->episodes);
  const KnowledgeBase kept = *kb;
  nlohmann::json free = nlohmann::json::array();
  std::vector<std::string> listed;
  for (auto [a, b] : pairs) {
    free.push_back(nlohmann::json::array({assembly.parts[a].id, assembly.parts[b].id}));
    listed.push_back(fmt::format("free({}, {})", assembly.parts[a].id, assembly.parts[b].id));
  }
  const AddResult added = kb->add_free(sentence, std::move(pairs), episode);
  if (db)
    if (auto e = db->add_advice(*kb->find(added.id))) {
      *kb = kept;
      return refusal(raw, fmt::format("the answer was not taken: {}", format_as(*e)), "advice");
    }
  undone.clear();
  Reply r;
  r.text = fmt::format("understood: {}\n  recorded as advice {}: {}, not asked again", understood, added.id,
                       fmt::join(listed, "; "));
  r.json = {{"input", raw},           {"ok", true},   {"kind", "advice"},         {"advice_id", added.id},
            {"added", nlohmann::json::array()}, {"free", free}, {"understood", understood}, {"answer_to", question}};
  if (const std::string done = was_open ? completion_line() : std::string(); !done.empty()) {
    r.text += "\n" + done;
    r.json["teaching_complete"] = true;
  }
  return r;
}

// :show PART...: one demonstrated sequence; its order, with the others', is asked about first.
Reply Session::show_command(const CommandCall& call, Reply r) {
  const std::string kind = r.json.value("kind", "command") == "demonstration" ? "demonstration" : "command";
  const Demonstration d = read_demonstration(assembly, call.arg);
  if (!d.error.empty()) return refusal(call.raw, fmt::format("not a demonstration: {}", d.error), kind.c_str());
  if (const auto why = broken_by(*kb, d.sequence))
    return refusal(call.raw, fmt::format("this demonstration is refused: {}", *why), kind.c_str());
  demos.push_back(d.sequence);
  AskState s = ask_state();
  std::size_t common = 0;
  for (std::size_t b = 0; b < assembly.size(); ++b)
    s.candidates[b].for_each([&](std::size_t a) {
      common += s.closure[b].contains(a) || s.free[b].contains(a) || interchangeable(s, a, b) ? 0 : 1;
    });
  std::vector<std::string_view> ids;
  for (PartIndex p : d.sequence) ids.push_back(assembly.parts[p].id);
  r.text = fmt::format("watched: {}\n  {} demonstration{}; {} pair{} in the same order in all of them, not yet advice "
                       "(:ask asks about them first)",
                       fmt::join(ids, " → "), demos.size(), demos.size() == 1 ? "" : "s", common, common == 1 ? "" : "s");
  r.json["demonstration"] = ids;
  r.json["demonstrations"] = demos.size();
  r.json["candidate_pairs"] = common;
  return r;
}

}  // namespace heed::repl
