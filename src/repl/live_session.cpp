#include "repl/live_session.hpp"

#include <fmt/format.h>

#include <sstream>
#include <string_view>

#include "heed/graph.hpp"
#include "commands.hpp"
#include "examples.hpp"
#include "session.hpp"

namespace heed::repl {

namespace {

std::string trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

/// The prompt's word for the trainer's state (Session::prompt()), and "failed".
const char* state_word(const LearnerTrainer::Snapshot& snap, std::uint64_t ticket) {
  if (!snap.failure.empty()) return "failed";
  if (snap.ticket < ticket) return "adapting";
  if (snap.converged) return "ready";
  if (snap.idle) return "stuck";
  return "adapting";
}

}  // namespace

Expected<std::unique_ptr<LiveSession>> LiveSession::create(const ReplOptions& options, std::function<void()> on_change) {
  auto s = Session::create(options, /*interactive=*/true, std::move(on_change));
  if (!s) return s.error();
  std::unique_ptr<LiveSession> live(new LiveSession());
  live->s_ = std::move(s).value();
  return live;
}

LiveSession::~LiveSession() = default;

std::string LiveSession::remote_refusal(const std::string& line) {
  const std::string t = trimmed(line);
  if (t.empty() || t.front() != ':') return {};
  std::istringstream words(t.substr(1));
  std::string name, arg;
  words >> name;
  std::getline(words >> std::ws, arg);
  const Command* c = find_command(name);
  if (c == nullptr) return {};  // the session refuses it itself, with a suggestion
  if (c->name == "save" || c->name == "load" || (c->name == "graph" && !trimmed(arg).empty()))
    return fmt::format(":{} reads or writes files on the machine that runs heed serve, so the page does not offer it: "
                       "use the REPL there (the page draws the graph itself)",
                       c->name);
  if (c->name == "quit") return ":quit would end the session for every open page: stop heed serve where it runs (Ctrl-C)";
  return {};
}

LiveSession::Answer LiveSession::handle_line(const std::string& line) {
  if (std::string why = remote_refusal(line); !why.empty())
    return Answer{false, why, {{"input", line}, {"ok", false}, {"error", why}, {"refused", true}}};
  Reply r = s_->handle_line(line);
  return Answer{r.ok, std::move(r.text), std::move(r.json)};
}

nlohmann::json LiveSession::assembly_view() const {
  const Assembly& a = s_->assembly;
  nlohmann::json parts = nlohmann::json::array();
  for (const auto& p : a.parts)
    parts.push_back({{"id", p.id}, {"name", p.name}, {"plural", p.plural}, {"colour", p.colour}});
  nlohmann::json physical = nlohmann::json::array();
  for (auto [b, af] : a.physical) physical.push_back({a.parts[b].id, a.parts[af].id});
  return {{"name", a.name},
          {"description", a.description},
          {"parts", parts},
          {"physical", physical},
          {"method", std::string(learn::to_string(s_->method))},
          {"seed", s_->options.seed},
          {"examples", example_sentences(a, *s_->translator)}};
}

nlohmann::json LiveSession::knowledge_view() const {
  nlohmann::json j;
  // The same answers as :advice and :count, so that the page says what the REPL says.
  const Reply advice = s_->answer(":advice");
  j["advice"] = advice.json.value("advice", nlohmann::json::array());
  j["part_constraints"] = advice.json.value("part_constraints", 0);
  j["action_constraints"] = advice.json.value("action_constraints", 0);
  const Reply count = s_->answer(":count");
  j["sequences_text"] = count.text;
  for (const auto& [key, value] : count.json.items())
    if (key.starts_with("sequences") || key.starts_with("physical_sequences")) j[key] = value;
  nlohmann::json unmet = nlohmann::json::array();
  for (const auto& c : s_->kb->unmet_wishes()) unmet.push_back(describe(s_->assembly, c));
  j["unmet_wishes"] = unmet;
  return j;
}

nlohmann::json LiveSession::trainer_view() const {
  const auto snap = s_->trainer->snapshot();
  const Assembly& a = s_->assembly;
  nlohmann::json parts = nlohmann::json::array();
  for (auto p : snap->plan.parts) parts.push_back(a.parts[p].id);
  nlohmann::json actions = nlohmann::json::array();
  for (auto [part, act] : snap->plan.actions) actions.push_back({a.parts[part].id, std::string(to_string(act))});
  nlohmann::json violated = nlohmann::json::array();
  for (const auto& c : snap->plan.violated) violated.push_back(describe(a, c));
  nlohmann::json physics = nlohmann::json::array();  // what the plan breaks of the physics
  for (const auto& b : describe_physics_broken(a, snap->plan.physics_violated)) physics.push_back(b);
  return {{"state", state_word(*snap, s_->ticket)},
          {"taken_up", snap->ticket >= s_->ticket},
          {"episodes", snap->episodes},
          {"episodes_since_advice", snap->episodes_since_advice},
          {"converged", snap->converged},
          {"idle", snap->idle},
          {"adapted_after", snap->adapted_after ? nlohmann::json(*snap->adapted_after) : nlohmann::json(nullptr)},
          {"violation_rate", snap->violation_rate},
          {"failure", snap->failure},
          {"pace", s_->options.pace},
          {"plan",
           {{"parts", parts},
            {"actions", actions},
            {"violations", snap->plan.violations},
            {"violated", violated},
            {"physics_broken", physics},
            {"tradeoff_only", snap->plan.tradeoff_only},
            {"complete", snap->plan.complete},
            {"valid", snap->plan.buildable()}}}};
}

std::string LiveSession::graph_dot(bool with_physical) const {
  return render_dot(s_->assembly, precedence_graph(*s_->kb, with_physical));
}

}  // namespace heed::repl
