// :help's example sentences, built from the loaded assembly's own words, and every example
// sentence and sample session of README.md, docs/*.md and :help, run and compared with the
// text of the documentation, so that docs cannot drift.
#include "repl/examples.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>
#include <cstring>
#include <optional>

#include "heed/generate.hpp"
#include "support/test_support.hpp"

namespace heed::repl {
namespace {

/// Every word of the assembly's vocabulary (colours, names, plurals, synonyms).
std::set<std::string> vocabulary(const Assembly& a) {
  std::set<std::string> w;
  auto add = [&](const std::string& phrase) {
    std::istringstream in(phrase);
    for (std::string x; in >> x;) w.insert(x);
  };
  for (const auto& p : a.parts) {
    add(p.colour);
    add(p.name);
    add(p.plural);
    for (const auto& s : p.synonyms) add(s);
  }
  return w;
}

/// The words of the examples that are not grammar words.
std::set<std::string> content_words(const std::vector<std::string>& examples) {
  static const std::set<std::string> grammar = {"the", "a", "an", "before", "start", "with", "last", "don't", "place",
                                                "preferably", "put"};
  std::set<std::string> w;
  for (const auto& e : examples) {
    std::istringstream in(e);
    for (std::string x; in >> x;) {
      if (x.back() == '.') x.pop_back();
      for (auto& c : x) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (!grammar.contains(x)) w.insert(x);
    }
  }
  return w;
}

/// Checks what every assembly's examples must be: 3 to 5, distinct, each accepted on an
/// empty knowledge base (understood and physically possible), in the assembly's own words.
void expect_usable(const Assembly& a, const std::vector<std::string>& examples) {
  EXPECT_GE(examples.size(), 3u) << a.name;
  EXPECT_LE(examples.size(), 5u) << a.name;
  EXPECT_EQ(std::set<std::string>(examples.begin(), examples.end()).size(), examples.size());
  const Translator t(a);
  for (const auto& e : examples) {
    KnowledgeBase kb(a);
    const AdviceOutcome o = give_advice(t, kb, e);
    EXPECT_TRUE(o.ok()) << a.name << ": " << e << "\n" << o.message();
  }
  const auto own = vocabulary(a);
  for (const auto& w : content_words(examples)) EXPECT_TRUE(own.contains(w)) << a.name << ": '" << w << "'";
}

TEST(Examples, CranfieldInItsOwnWords) {
  const Assembly a = test::builtin("cranfield");
  const auto ex = example_sentences(a, Translator(a));
  expect_usable(a, ex);
  EXPECT_EQ(ex, (std::vector<std::string>{"The red round pegs before the shaft.", "Start with a yellow faceplate.", "The faceplate last.",
                                            "Don't place the lever before the spacer.", "Preferably put the shaft before the spacer."}));
}

TEST(Examples, PyramidHasNoCranfieldWords) {
  const Assembly a = test::builtin("pyramid");
  const auto ex = example_sentences(a, Translator(a));
  expect_usable(a, ex);
  for (const char* cranfield : {"shaft", "peg", "pegs", "faceplate", "lever", "spacer", "yellow faceplate"})
    for (const auto& e : ex) EXPECT_EQ(e.find(cranfield), std::string::npos) << e;
  EXPECT_EQ(ex, (std::vector<std::string>{"The red blocks before the blue blocks.", "Start with a red block.", "The yellow block last.",
                                            "Don't place the blue block before the red block.",
                                            "Preferably put the red block before the yellow block."}));
}

TEST(Examples, AGeneratedAssembly) {
  auto g = generate_assembly({.parts = 12, .kinds = 4, .seed = 3});
  ASSERT_TRUE(g) << format_as(g.error());
  const auto ex = example_sentences(*g, Translator(*g));
  expect_usable(*g, ex);
  EXPECT_EQ(ex, (std::vector<std::string>{"The red pegs before the shaft.", "Start with a red peg.", "The gear last.",
                                            "Don't place the gear before the shaft.", "Preferably put the shaft before the peg."}));
}

// Issue 26, item 5: a file with an oak side panel was told "start with a oak side panel".
TEST(Examples, TheArticleFitsTheColour) {
  auto a = parse_assembly(R"(
[[part]]
id = "panel"
colour = "oak"
name = "side panel"
[[part]]
id = "shelf"
colour = "white"
name = "shelf"
[[part]]
id = "top"
colour = "oak"
name = "top board"
[physical]
precedence = [["panel", "top"]]
)", "test");
  ASSERT_TRUE(a) << format_as(a.error());
  const auto ex = example_sentences(*a, Translator(*a));
  expect_usable(*a, ex);
  EXPECT_NE(std::find(ex.begin(), ex.end(), "Start with an oak side panel."), ex.end()) << ::testing::PrintToString(ex);
  for (const auto& e : ex) EXPECT_EQ(e.find(" a oak"), std::string::npos) << e;
}

TEST(Examples, ALargeGeneratedAssemblyStaysQuickAndUsable) {
  auto g = generate_assembly({.parts = 128, .kinds = 40, .seed = 9});
  ASSERT_TRUE(g) << format_as(g.error());
  expect_usable(*g, example_sentences(*g, Translator(*g)));
}

TEST(Examples, HelpTextGolden) {
  for (const std::string name : {"cranfield", "pyramid"}) {
    const Assembly a = test::builtin(name);
    test::expect_golden("help_examples_" + name + ".txt", help_text(a, Translator(a)));
  }
}

// ---- the documentation's examples ----

/// A code block of a Markdown file: fenced (```) or indented by four spaces, its lines
/// without the block's indentation.
struct Block {
  std::string where;  ///< file:line of its first line
  std::vector<std::string> lines;
};

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<Block> code_blocks(const std::string& relative) {
  const auto lines = split_lines(test::read_file(test::source_path(relative)));
  std::vector<Block> blocks;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string t = trim(lines[i]);
    if (t.rfind("```", 0) == 0) {  // fenced: strip the fence's own indentation
      const std::size_t indent = lines[i].find('`');
      Block b{relative + ":" + std::to_string(i + 2), {}};
      for (++i; i < lines.size() && trim(lines[i]).rfind("```", 0) != 0; ++i)
        b.lines.push_back(lines[i].size() >= indent ? lines[i].substr(indent) : trim(lines[i]));
      blocks.push_back(std::move(b));
    } else if (lines[i].rfind("    ", 0) == 0 && !t.empty() && (i == 0 || trim(lines[i - 1]).empty())) {
      Block b{relative + ":" + std::to_string(i + 1), {}};
      for (; i < lines.size() && (lines[i].rfind("    ", 0) == 0 || trim(lines[i]).empty()); ++i)
        b.lines.push_back(lines[i].size() >= 4 ? lines[i].substr(4) : std::string());
      while (!b.lines.empty() && b.lines.back().empty()) b.lines.pop_back();
      blocks.push_back(std::move(b));
    }
  }
  return blocks;
}

/// Every line of `expected` appears in `actual`, in this order: "..." alone stands for any
/// lines, a line ending in "..." for any line that starts with the rest.
testing::AssertionResult appears_in_order(const std::vector<std::string>& expected, const std::string& actual) {
  const auto got = split_lines(actual);
  std::size_t at = 0;
  for (const auto& want : expected) {
    if (trim(want) == "..." || trim(want).empty()) continue;
    const bool prefix = want.size() > 3 && want.compare(want.size() - 3, 3, "...") == 0;
    const std::string w = prefix ? want.substr(0, want.size() - 3) : want;
    while (at < got.size() && !(prefix ? got[at].rfind(w, 0) == 0 : got[at] == w)) ++at;
    if (at == got.size()) return testing::AssertionFailure() << "the documented line\n  " << want << "\nis not in\n" << actual;
    ++at;
  }
  return testing::AssertionSuccess();
}

constexpr const char* kDocs[] = {"README.md",        "docs/repl.md",       "docs/grammar.md", "docs/persistence.md",
                                 "docs/assemblies.md", "docs/experiments.md", "docs/learning.md", "docs/performance.md",
                                 "docs/design.md"};

bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

/// The REPL's prompt at the start of a documented line: what follows is typed.
std::optional<std::string> typed(const std::string& line) {
  for (const char* p : {"heed [ready]> ", "heed [adapting]> ", "heed [stuck]> "})
    if (starts_with(line, p)) return line.substr(std::strlen(p));
  return std::nullopt;
}

/// The assembly a documented command names (-a/--assembly), else Cranfield.
std::vector<std::string> assembly_args(const std::vector<std::string>& lines) {
  for (const auto& l : lines) {
    if (!starts_with(l, "$ ")) continue;
    std::istringstream words(l);
    for (std::string w, prev; words >> w; prev = w)
      if (prev == "--assembly" || prev == "-a") return {"--assembly", w.find('/') != std::string::npos ? test::source_path(w) : w};
  }
  return {};
}

// A sample REPL session (lines after a `heed [ready]> ` prompt are typed) is piped into heed
// and its documented answers must appear in what heed prints, in order.
TEST(DocExamples, EverySampleReplSessionRunsAsDocumented) {
  std::size_t sessions = 0;
  for (const char* doc : kDocs)
    for (const auto& b : code_blocks(doc)) {
      if (std::none_of(b.lines.begin(), b.lines.end(), [](const std::string& l) { return typed(l).has_value(); }))
        continue;
      ++sessions;
      test::TempDir dir;
      std::string input;
      std::vector<std::string> expected;
      bool started = false;
      for (const auto& l : b.lines) {
        if (auto t = typed(l)) {
          started = true;
          std::string line = *t;
          // Files a command writes go to a temporary directory.
          for (const char* c : {":graph ", ":save ", ":load "})
            if (starts_with(line, c) && line.find(' ', std::strlen(c)) == std::string::npos)
              line = std::string(c) + dir.file(line.substr(std::strlen(c)));
          input += line + "\n";
        } else if (started) {
          expected.push_back(l);
        }
      }
      auto r = test::run_heed(assembly_args(b.lines), input);
      EXPECT_EQ(r.status, 0) << b.where << "\n" << r.err;
      EXPECT_TRUE(appears_in_order(expected, r.out)) << b.where;
    }
  EXPECT_GE(sessions, 2U);  // README.md and docs/repl.md
}

// A `heed translate` transcript (its `> ` lines are the sentences) is run as one dialogue
// and must print what the documentation shows, in order.
TEST(DocExamples, EveryTranslateTranscriptRunsAsDocumented) {
  std::size_t transcripts = 0;
  for (const char* doc : kDocs)
    for (const auto& b : code_blocks(doc)) {
      const auto first = std::find_if(b.lines.begin(), b.lines.end(), [](const std::string& l) { return !trim(l).empty(); });
      if (first == b.lines.end()) continue;
      const bool command = starts_with(*first, "$ ") && first->find("heed translate") != std::string::npos;
      if (!command && !starts_with(*first, "> ")) continue;
      ++transcripts;
      std::string input;
      std::vector<std::string> expected;
      bool continued = false;  // a command line ending in a backslash goes on
      for (const auto& l : b.lines) {
        if (starts_with(l, "$ ") || continued) {
          continued = !l.empty() && l.back() == '\\';
          continue;
        }
        if (starts_with(l, "> ")) input += l.substr(2) + "\n";
        expected.push_back(l);
      }
      std::vector<std::string> args = {"translate"};
      for (auto& a : assembly_args(b.lines)) args.push_back(a);
      auto r = test::run_heed(args, input);
      EXPECT_TRUE(appears_in_order(expected, r.out)) << b.where;
    }
  EXPECT_GE(transcripts, 5U);
}

// A documented `printf '...' | heed --json` runs: one JSON object per line, exit 0.
TEST(DocExamples, EveryPipedJsonCommandRuns) {
  std::size_t commands = 0;
  const std::string head = "$ printf '", tail = "' | heed --json";
  for (const char* doc : kDocs)
    for (const auto& b : code_blocks(doc))
      for (const auto& l : b.lines) {
        if (!starts_with(l, head.c_str()) || l.size() < head.size() + tail.size() ||
            l.compare(l.size() - tail.size(), tail.size(), tail) != 0)
          continue;
        const std::string format = l.substr(head.size(), l.size() - head.size() - tail.size());
        if (format.find('\'') != std::string::npos) continue;
        ++commands;
        std::string input;
        for (std::size_t k = 0; k < format.size(); ++k) {
          if (format[k] == '\\' && k + 1 < format.size() && format[k + 1] == 'n') {
            input += '\n';
            ++k;
          } else {
            input += format[k];
          }
        }
        auto r = test::run_heed({"--json"}, input);
        EXPECT_EQ(r.status, 0) << b.where << ": " << l << "\n" << r.err;
        const auto lines = test::json_lines(r.out);
        EXPECT_EQ(lines.size(), static_cast<std::size_t>(std::count(input.begin(), input.end(), '\n'))) << l;
        for (const auto& j : lines) EXPECT_TRUE(j["ok"].get<bool>()) << b.where << ": " << j;
      }
  EXPECT_GE(commands, 1U);
}

/// The prose of a Markdown file, without its code blocks and `code` spans, as one line with
/// single spaces.
std::string prose(const std::string& relative) {
  std::string out;
  bool fenced = false, indented = false, blank = true, code = false;
  for (const auto& l : split_lines(test::read_file(test::source_path(relative)))) {
    if (trim(l).rfind("```", 0) == 0) {
      fenced = !fenced;
      continue;
    }
    // An indented code block starts after a blank line (as code_blocks() reads it); an
    // indented line right after text goes on a list item.
    indented = l.rfind("    ", 0) == 0 && (indented || blank);
    blank = trim(l).empty();
    if (blank) code = false;  // a `code` span may go on to the next line, not past a paragraph
    if (fenced || indented) continue;
    for (char c : l) {
      if (c == '`') code = !code;
      else if (!code && (c != ' ' || (!out.empty() && out.back() != ' '))) out += c;
    }
    if (!out.empty() && out.back() != ' ') out += ' ';
  }
  return out;
}

/// Every "double-quoted" phrase of `text`, in order.
std::vector<std::string> quoted(const std::string& text) {
  std::vector<std::string> v;
  for (std::size_t open = text.find('"'); open != std::string::npos; open = text.find('"', open)) {
    const std::size_t close = text.find('"', open + 1);
    if (close == std::string::npos) break;
    std::string q = text.substr(open + 1, close - open - 1);
    std::string one;  // line breaks and runs of spaces as one space
    for (char c : q)
      if (c != ' ' || (!one.empty() && one.back() != ' ')) one += c;
    v.push_back(trim(one));
    open = close + 1;
  }
  return v;
}

/// The assemblies the documentation's examples are about, in the order they are tried.
std::vector<std::pair<std::string, Assembly>> doc_assemblies() {
  std::vector<std::pair<std::string, Assembly>> v;
  v.emplace_back("cranfield", test::builtin("cranfield"));
  v.emplace_back("gearbox", test::builtin(test::source_path("assemblies/gearbox.toml")));
  v.emplace_back("pyramid", test::builtin("pyramid"));
  return v;
}

/// What Heed makes of one sentence said alone: on the first assembly that understands it, its
/// echo and predicates (or that it was answered as a question); else why Cranfield refused it.
std::string reading(const std::vector<std::pair<std::string, Assembly>>& assemblies, const std::string& s) {
  for (const auto& [name, a] : assemblies) {
    const Translator tr(a);
    KnowledgeBase kb(a);
    Dialogue d(tr);
    const AdviceOutcome o = give_advice(d, kb, s);
    if (o.translation.intent == Intent::Question) return "answered as a question on " + name;
    if (!o.ok() || o.translation.intent == Intent::Chat) continue;
    std::string r = "on " + name + ": " + o.translation.echo;
    for (const auto& p : o.predicates_text) r += "\n    " + p;
    return r;
  }
  const Translator tr(assemblies.front().second);
  KnowledgeBase kb(assemblies.front().second);
  Dialogue d(tr);
  const std::string m = give_advice(d, kb, s).message();
  return "not understood alone: " + m.substr(0, m.find('\n'));
}

// Every example sentence quoted in the prose of README.md and docs/*.md (three words or more,
// not a pattern with X, Y or "..."), said alone: how Heed reads it is pinned in a golden file,
// so a change in the grammar shows beside the sentence a page uses it for. Sentences that need
// an earlier line ("the other one", corrections) are recorded as what they do alone.
TEST(DocExamples, ProseSentencesReadAsPinned) {
  const auto assemblies = doc_assemblies();
  std::string out;
  std::size_t sentences = 0;
  std::vector<std::string> docs(std::begin(kDocs), std::end(kDocs));
  docs.emplace_back("docs/web.md");
  for (const auto& doc : docs) {
    std::set<std::string> seen;
    std::string section;
    for (const auto& q : quoted(prose(doc))) {
      std::istringstream words(q);
      std::vector<std::string> w;
      for (std::string x; words >> x;) w.push_back(x);
      const bool pattern = std::any_of(w.begin(), w.end(), [](const std::string& x) {
        return x == "X" || x == "Y" || x == "A" || x == "B" || x == "Xs" || x == "N" || x.find("...") != std::string::npos ||
               x.find("\u2026") != std::string::npos || x.find("**") != std::string::npos;
      });
      if (w.size() < 3 || pattern || !seen.insert(q).second) continue;
      section += "\"" + q + "\"\n  " + reading(assemblies, q) + "\n";
      ++sentences;
    }
    if (!section.empty()) out += "## " + doc + "\n" + section;
  }
  EXPECT_GE(sentences, 100U);
  test::expect_golden("docs_prose_sentences.txt", out);
}

// The documentation says of many sentences that Heed reads them as another ("X" is "Y", most
// of them in docs/grammar.md): on the assembly that understands the second, both give the
// same predicates.
TEST(DocExamples, ProseEquivalencesHold) {
  const auto assemblies = doc_assemblies();
  std::string text;
  for (const char* doc : kDocs) text += prose(doc);
  text += prose("docs/web.md");
  std::size_t pairs = 0;
  std::string checked_pairs;
  for (std::size_t at = text.find("\" is \""); at != std::string::npos; at = text.find("\" is \"", at + 1)) {
    const std::size_t open = text.rfind('"', at - 1);
    const std::size_t close = text.find('"', at + 6);
    ASSERT_NE(open, std::string::npos);
    ASSERT_NE(close, std::string::npos);
    const auto said = quoted(text.substr(open, at + 1 - open)).front();
    const auto meant = quoted(text.substr(at + 5, close + 1 - (at + 5))).front();
    // Words and phrases ("teh" is "the", "plug of oil" is "oil plug"), not sentences.
    if (std::count(meant.begin(), meant.end(), ' ') < 2) continue;
    bool checked = false;
    for (const auto& [name, a] : assemblies) {
      const Translator tr(a);
      KnowledgeBase kb1(a), kb2(a);
      const AdviceOutcome m = give_advice(tr, kb1, meant);
      if (!m.ok()) continue;
      const AdviceOutcome o = give_advice(tr, kb2, said);
      EXPECT_TRUE(o.ok()) << name << ": \"" << said << "\"\n" << o.message();
      EXPECT_EQ(o.predicates_text, m.predicates_text) << name << ": \"" << said << "\" is \"" << meant << "\"";
      checked = true;
      break;
    }
    EXPECT_TRUE(checked) << "no assembly understands \"" << meant << "\"";
    ++pairs;
    checked_pairs += "\n  \"" + said + "\" is \"" + meant + "\"";
  }
  EXPECT_GE(pairs, 6U) << checked_pairs;
}

/// The quoted sentences of README.md's paragraph on how workers talk, in order.
std::vector<std::string> readme_sentences() {
  const std::string readme = test::read_file(test::source_path("README.md"));
  const auto b = readme.find("Workers talk the way they talk:");
  const auto e = readme.find("Heed says back", b);
  EXPECT_NE(b, std::string::npos);
  EXPECT_NE(e, std::string::npos);
  std::string para = readme.substr(b, e - b);
  std::replace(para.begin(), para.end(), '\n', ' ');
  std::vector<std::string> v;
  for (std::size_t open = para.find('"'); open != std::string::npos; open = para.find('"', open)) {
    const std::size_t close = para.find('"', open + 1);
    if (close == std::string::npos) break;
    v.push_back(para.substr(open + 1, close - open - 1));
    open = close + 1;
  }
  return v;
}

// README.md's example sentences, said in its order to one dialogue on Cranfield: each is
// understood (advice or a correction accepted, a question answered), none fails.
TEST(DocExamples, ReadmeSentencesAreUnderstoodInOrder) {
  const auto sentences = readme_sentences();
  ASSERT_GE(sentences.size(), 8U);
  std::string input;
  for (const auto& s : sentences) input += s + "\n";
  auto r = test::run_heed({"translate", "--json"}, input);
  EXPECT_EQ(r.status, 0) << r.err;
  const auto j = test::json_lines(r.out);
  ASSERT_EQ(j.size(), sentences.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string kind = j[i]["kind"];
    EXPECT_TRUE(kind == "question" || j[i]["ok"].get<bool>()) << sentences[i] << "\n" << j[i];
    EXPECT_NE(kind, "chat") << sentences[i];
  }
}

/// The sentences of :help (the examples, then "Ask, and correct yourself"), in order.
std::vector<std::string> help_sentences(const std::string& help) {
  std::vector<std::string> v;
  const auto lines = split_lines(help);
  enum { None, Examples, Ask } part = None;
  for (const auto& l : lines) {
    if (l.find("you could say:") != std::string::npos) { part = Examples; continue; }
    if (starts_with(l, "Ask, and correct yourself")) { part = Ask; continue; }
    if (starts_with(l, "\"It\"") || starts_with(l, "Commands")) { part = None; continue; }
    if (part == None || trim(l).empty()) continue;
    // Sentences are separated by two or more spaces; a note in brackets is not said.
    std::string rest = trim(l);
    for (std::size_t k; !rest.empty(); rest = k == std::string::npos ? std::string() : trim(rest.substr(k))) {
      k = rest.find("  ");
      std::string s = trim(rest.substr(0, k));
      if (!s.empty() && s.front() != '(') v.push_back(s);
    }
  }
  return v;
}

// :help's sentences, said in its order to one dialogue: the examples are accepted, the
// questions answered, the corrections carried out (a test of the whole manual, not only of
// each example on an empty knowledge base).
TEST(DocExamples, HelpSentencesWorkInOrder) {
  for (const std::string name : {"cranfield", "pyramid"}) {
    const Assembly a = test::builtin(name);
    const Translator tr(a);
    const auto sentences = help_sentences(help_text(a, tr));
    ASSERT_GE(sentences.size(), 10U) << name;
    KnowledgeBase kb(a);
    Dialogue d(tr);
    std::size_t questions = 0, corrections = 0;
    for (const auto& s : sentences) {
      const AdviceOutcome o = give_advice(d, kb, s);
      if (o.translation.intent == Intent::Question) {
        ++questions;
        continue;
      }
      EXPECT_NE(o.translation.intent, Intent::Chat) << name << ": " << s;
      EXPECT_TRUE(o.ok()) << name << ": " << s << "\n" << o.message();
      corrections += o.translation.intent == Intent::Correction ? 1 : 0;
    }
    EXPECT_GE(questions, 4U) << name;
    EXPECT_GE(corrections, 3U) << name;
  }
}

}  // namespace
}  // namespace heed::repl
