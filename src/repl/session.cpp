#include "session.hpp"

#include "heed/ascii.hpp"
#include "heed/counted.hpp"
#include "repl/questions.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "heed/count_json.hpp"
#include "heed/counting.hpp"
#include "heed/graph.hpp"
#include "commands.hpp"
#include "cost_report.hpp"
#include "examples.hpp"
#include "repl/outcome_json.hpp"
#include "sparkline.hpp"

namespace heed::repl {

namespace {

using Snapshot = LearnerTrainer::Snapshot;

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

nlohmann::json ids(const Assembly& a, const std::vector<PartIndex>& parts) {
  nlohmann::json j = nlohmann::json::array();
  for (auto p : parts) j.push_back(a.parts[p].id);
  return j;
}

/// The relations of the assembly's own count: no advice, then the physics.
CountQuery physics_query(const Assembly& a) {
  const KnowledgeBase none(a);
  return CountQuery{none.predecessors(true, false), none.predecessors(true, true)};
}

std::string plan_text(const Assembly& a, const learn::Plan& p) {
  std::vector<std::string_view> names;
  for (auto x : p.parts) names.push_back(a.parts[x].id);
  std::string s = names.empty() ? std::string("(no part finished)") : fmt::format("{}", fmt::join(names, " → "));
  if (!p.complete) s += "  (incomplete)";
  return s;
}


/// The common fields of every JSON reply.
void add_state(const Session& s, const Snapshot& snap, nlohmann::json& j) {
  if (const auto c = s.counts())
    put_count(j, "sequences", c->advice);
  else
    j["sequences"] = nullptr, j["sequences_kind"] = "counting";
  j["plan"] = ids(s.assembly, snap.plan.parts);
  j["plan_violations"] = snap.plan.violations;
  nlohmann::json unmet = nlohmann::json::array();  // soft advice that cannot be met, not trained on
  for (const auto& c : s.kb->unmet_wishes()) unmet.push_back(describe(s.assembly, c));
  nlohmann::json traded = nlohmann::json::array();  // soft wishes the plan trades for time
  for (const auto& w : traded_wishes(s, snap.plan)) {
    unmet.push_back(describe(s.assembly, w.wish));
    traded.push_back({{"wish", describe(s.assembly, w.wish)},
                      {"extra_seconds", w.extra_seconds ? nlohmann::json(*w.extra_seconds) : nlohmann::json(nullptr)}});
  }
  j["unmet_wishes"] = unmet;
  j["traded_wishes"] = traded;
  nlohmann::json physics = nlohmann::json::array();
  for (const auto& c : snap.plan.physics_violated) physics.push_back(describe(s.assembly, c));
  j["physics"] = std::string(learn::physics_name(s.hyper.physics_known));
  j["physics_violated"] = physics;
  j["plan_valid"] = snap.plan.buildable();
  j["plan_complete"] = snap.plan.complete;
  j["episodes"] = snap.episodes;
  j["converged"] = snap.converged;
  j["adapted_after"] = snap.adapted_after ? nlohmann::json(*snap.adapted_after) : nlohmann::json(nullptr);
  j["violation_rate"] = snap.violation_rate;
  add_cost_json(s, snap.plan, j);
}

/// What sequences_line() says, for JSON: the physically possible count beside `sequences`.
void add_physical(const Session& s, nlohmann::json& j) {
  if (const auto c = s.counts())
    put_count(j, "physical_sequences", c->both);
  else
    j["physical_sequences"] = nullptr, j["physical_sequences_kind"] = "counting";
}

/// When the plan became what it is: valid (advice and physics met), or why not yet.
std::string plan_when(const Session& s, const Snapshot& snap) {
  const bool buildable = snap.plan.physics_violated.empty();
  if (snap.ticket < s.ticket) return "still taking up the advice";
  if (snap.converged && snap.adapted_after)
    return fmt::format("{} after {} episode{}", buildable ? "valid" : "meets the advice", *snap.adapted_after,
                       *snap.adapted_after == 1 ? "" : "s");
  if (snap.plan.valid()) return buildable ? "valid, still settling" : "meets the advice, still settling";
  if (snap.idle) return fmt::format("no valid plan after {}", counted(snap.episodes_since_advice, "episode"));
  return "still adapting";
}

/// "3 violations, 1 of them of soft advice", or, when only soft wishes are traded for time,
/// what they would cost; then the physics the plan breaks (told physics, or still adapting).
std::string plan_violations(const Session& s, const learn::Plan& plan) {
  std::size_t soft = 0;
  for (const auto& c : plan.violated) soft += c.soft ? 1 : 0;
  std::string v;
  if (plan.tradeoff_only) {
    v = "0 violations of the required advice; " + traded_text(traded_wishes(s, plan, 1), soft);
  } else {
    v = fmt::format("{} violation{}", plan.violations, plan.violations == 1 ? "" : "s");
    if (soft > 0) v += fmt::format(", {} of them of soft advice", soft);
  }
  const std::size_t unmet = s.kb->unmet_wishes().size();
  if (unmet > 0)
    v += fmt::format(" ({} soft wish{} cannot be met, see the answer that accepted {})", unmet, unmet == 1 ? "" : "es",
                     unmet == 1 ? "it" : "them");
  if (!plan.physics_violated.empty()) {
    const auto broken = describe_physics_broken(s.assembly, plan.physics_violated);
    std::string list = broken.front();
    for (std::size_t i = 1; i < broken.size() && i < 3; ++i) list += "; " + broken[i];
    if (broken.size() > 3) list += fmt::format("; {} more", broken.size() - 3);
    v += fmt::format("; {} physics violation{}: {}", plan.physics_violated.size(),
                     plan.physics_violated.size() == 1 ? "" : "s", list);
  }
  return v;
}

std::string plan_line(const Session& s, const Snapshot& snap) {
  return fmt::format("plan: {}\n      {}; {}; episode {}; {:.1f}% of recent training episodes violate{}",
                     plan_text(s.assembly, snap.plan), plan_violations(s, snap.plan), plan_when(s, snap), snap.episodes,
                     100.0 * snap.violation_rate, cost_line(s, snap.plan));
}

std::string sequences_line(const CountPair& c) {
  const auto& advice = c.advice;
  const auto& both = c.both;
  if (advice.exact() && both.exact() && advice.digits == both.digits)
    return fmt::format("sequences left: {}", advice.text());
  return fmt::format("sequences left: {} ({} of them physically possible)", advice.text(), both.text());
}

/// The count line of an answer: the counts, or a note that they follow when ready.
std::string sequences_line(const Session& s) {
  if (const auto c = s.counts_to_show()) return sequences_line(*c);
  return "sequences left: counting… (shown when ready, or ask :count)";
}

Reply failure(std::string input, Diagnostic d) {
  Reply r;
  r.ok = false;
  r.json = {{"input", input}, {"ok", false}, {"error", d.message}};
  if (d.column > 0) r.json["column"] = d.column;
  r.text = d.message;
  r.error = std::move(d);
  return r;
}

/// The wall-clock guard of a piped answer: ten minutes more than the budget takes at the
/// pace; HEED_SETTLE_GUARD_SECONDS (a positive number) sets it instead.
std::chrono::milliseconds piped_guard(const ReplOptions& o) {
  if (const char* env = std::getenv("HEED_SETTLE_GUARD_SECONDS"); env != nullptr) {
    char* end = nullptr;
    const double v = std::strtod(env, &end);
    if (end != env && *end == 0 && v > 0 && v < 1e9) return std::chrono::milliseconds(static_cast<std::int64_t>(v * 1000));
  }
  double seconds = 600;
  if (o.pace > 0 && o.budget > 0) seconds += static_cast<double>(o.budget) / o.pace;
  return std::chrono::milliseconds(static_cast<std::int64_t>(std::min(seconds, 1e9) * 1000));
}

}  // namespace

std::optional<PartIndex> part_named(const Assembly& a, std::string_view text) {
  const auto lower = [](std::string_view v) { return ascii_lower(v); };
  std::string t = lower(text);
  for (std::string_view article : {"the ", "a ", "an ", "one "})
    if (t.starts_with(article)) t.erase(0, article.size());
  std::optional<PartIndex> found;
  int by_name = 0;
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    const Part& part = a.parts[i];
    if (lower(part.id) == t) return static_cast<PartIndex>(i);
    const bool named = lower(part.name) == t || lower(part.colour + " " + part.name) == t ||
                       std::any_of(part.synonyms.begin(), part.synonyms.end(), [&](const std::string& s) { return lower(s) == t; });
    if (named) found = static_cast<PartIndex>(i), ++by_name;
  }
  return by_name == 1 ? found : std::nullopt;
}

namespace {

Reply command_error(const std::string& input, const std::string& message) {
  Reply r = failure(input, Diagnostic{"", 0, 1, message});
  return r;
}

}  // namespace

namespace {
/// Which process holds `path` open, as its command line: "heed serve --db s.heed (process
/// 1234)", found in /proc (the processes of this user); nullopt when none can be seen.
std::optional<std::string> holder_of(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = fs::canonical(path, ec);
  if (ec) return std::nullopt;
  const std::string self = std::to_string(::getpid());
  // Processes come and go while this looks: every step takes an error code, none throws.
  for (fs::directory_iterator proc("/proc", ec), end; !ec && proc != end; proc.increment(ec)) {
    const std::string pid = proc->path().filename().string();
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid == self) continue;
    std::error_code fe;
    for (fs::directory_iterator fd(proc->path() / "fd", fe); !fe && fd != end; fd.increment(fe)) {
      std::error_code le;
      if (fs::read_symlink(fd->path(), le) != target || le) continue;
      std::ifstream in(proc->path() / "cmdline", std::ios::binary);
      std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::replace(cmd.begin(), cmd.end(), '\0', ' ');
      while (!cmd.empty() && cmd.back() == ' ') cmd.pop_back();
      if (const auto slash = cmd.rfind('/', cmd.find(' ')); slash != std::string::npos) cmd.erase(0, slash + 1);
      return fmt::format("{} (process {})", cmd.empty() ? std::string("a program") : cmd, pid);
    }
  }
  return std::nullopt;
}
}  // namespace

Expected<SessionFileLock> SessionFileLock::acquire(const std::string& path) {
  // A few rounds: the file can vanish between the attempts (a creation that failed removes
  // the file it made, and a process that opened it meanwhile must lock the new one).
  for (int attempt = 0; attempt < 8; ++attempt) {
    SessionFileLock l;
    l.fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0644);
    l.made_ = l.fd_ >= 0;
    if (l.fd_ < 0 && errno == EEXIST) l.fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (l.fd_ < 0 && errno == ENOENT) continue;
    if (l.fd_ < 0)
      return Diagnostic{path, 0, 0, fmt::format("cannot open the session file to lock it: {}", std::strerror(errno))};
    if (::flock(l.fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno == EWOULDBLOCK) {
        l.made_ = false;  // the other heed has it now: never remove it
        const auto holder = holder_of(path);
        return Diagnostic{path, 0, 0,
                          fmt::format("another heed is already writing this session ({}): close it first, or use "
                                      "another file; heed plan and heed export can read it meanwhile",
                                      holder ? "it is " + *holder : std::string("a REPL or heed serve with --db on the same file"))};
      }
      return Diagnostic{path, 0, 0, fmt::format("cannot lock the session file: {}", std::strerror(errno))};
    }
    struct stat locked {}, named {};
    if (::fstat(l.fd_, &locked) == 0 && ::stat(path.c_str(), &named) == 0 && locked.st_dev == named.st_dev &&
        locked.st_ino == named.st_ino)
      return l;
  }
  return Diagnostic{path, 0, 0, "cannot lock the session file: it was removed and made again while heed started"};
}

void SessionFileLock::remove_made_file(const std::string& path) {
  if (!made_) return;
  std::error_code ec;
  for (const char* suffix : {"-wal", "-shm", "-journal", ""}) std::filesystem::remove(path + suffix, ec);
  made_ = false;
}

SessionFileLock& SessionFileLock::operator=(SessionFileLock&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(o.fd_, -1);
    made_ = std::exchange(o.made_, false);
  }
  return *this;
}

SessionFileLock::~SessionFileLock() {
  if (fd_ >= 0) ::close(fd_);
}

Expected<std::unique_ptr<Session>> Session::create(const ReplOptions& options, bool interactive,
                                                   LearnerTrainer::Notify notify) {
  auto m = learn::parse_method(options.method);
  if (!m) return Diagnostic{"--method", 0, 0, fmt::format("unknown method '{}' (expected irl-pbrs, irl-fb, irl-fbws or improved)", options.method)};
  if (!valid_pace(options.pace))
    return Diagnostic{"--pace", 0, 0, fmt::format("must be 0 (full speed), or between {} and {:.0f} episodes per second, not {:g}", kMinPace, kMaxPace, options.pace)};
  const auto physics = learn::parse_physics(options.physics);
  if (!physics) return Diagnostic{"--physics", 0, 0, fmt::format("must be 'known' or 'told', not '{}'", options.physics)};
  auto s = std::make_unique<Session>();
  s->options = options;
  s->method = *m;
  s->hyper.physics_known = *physics;
  s->interactive = interactive;
  s->notify = std::move(notify);
  s->settle_wait = interactive ? kTerminalSettleWait : piped_guard(options);

  auto a = load_assembly(options.assembly);
  if (!a) return a.error();
  s->assembly = std::move(a).value();
  // What a new session would be: checked before anything is created.
  auto probe = learn::Learner::create(s->assembly, s->hyper, s->method, options.seed);
  if (!probe) return probe.error();
  if (!options.db.empty()) {
    if (auto e = s->open_db()) return *e;
  }
  if (!s->kb) {  // a new session (a resumed one has adopted the stored advice)
    s->kb = std::make_unique<KnowledgeBase>(s->assembly);
    s->translator = std::make_unique<Translator>(s->assembly);
    s->dialogue = std::make_unique<Dialogue>(*s->translator);
  }
  // The worker wakes the terminal loop when a count it owes is ready.
  s->counter = std::make_unique<CountWorker>(CountOptions{}, s->notify);
  s->counter->keep(physics_query(s->assembly));
  s->start_trainer();
  return s;
}

std::optional<Diagnostic> Session::open_db() {
  const std::string& path = options.db;
  const auto settings = this->settings();
  // The file is locked before anything is read or written, created (empty) if it is missing,
  // so that of several REPLs started at once one makes the session and the others are refused.
  const store::Mode mode = options.assembly_given ? store::Mode::OpenOrCreate : store::Mode::Resume;
  if (auto e = store::Database::check(path, mode, &assembly, &settings)) return e;
  auto locked = SessionFileLock::acquire(path);
  if (!locked) return locked.error();
  file_lock = std::move(locked).value();
  // A missing, empty or blank file becomes a session of -a (or the default assembly); a stored
  // session decides the assembly and the method, and a conflicting -a or -m is an error.
  auto opened = store::Database::open(path, mode, &assembly, &settings);
  if (!opened) {
    file_lock.remove_made_file(path);  // a failed creation (a full disk) leaves nothing behind
    return opened.error();
  }
  db = std::make_unique<store::Database>(std::move(opened).value());
  if (db->created()) return std::nullopt;
  if (options.method_given && db->settings().method != method)
    return Diagnostic{path, 0, 0,
                      fmt::format("the session was trained with method {}, not {}: leave out --method, or use another file",
                                  learn::to_string(db->settings().method), learn::to_string(method))};
  if (options.physics_given && db->settings().hyper.physics_known != hyper.physics_known)
    return Diagnostic{path, 0, 0,
                      fmt::format("the session was trained with the physics {}, not {}: leave out --physics, or use another file",
                                  learn::physics_name(db->settings().hyper.physics_known), learn::physics_name(hyper.physics_known))};
  if (options.seed_given && db->settings().seed != options.seed)
    return Diagnostic{path, 0, 0,
                      fmt::format("the session was started with seed {}, not {}: leave out --seed, or use another file",
                                  db->settings().seed, options.seed)};
  assembly = db->assembly();
  translator = std::make_unique<Translator>(assembly);
  dialogue = std::make_unique<Dialogue>(*translator);
  resumed = true;
  return adopt(*db);
}

store::SessionSettings Session::settings() const { return store::SessionSettings{method, hyper, options.seed}; }

std::optional<Diagnostic> Session::adopt(const store::Database& from) {
  auto fresh = std::make_unique<KnowledgeBase>(assembly);
  if (auto e = from.restore_into(*fresh)) return e;
  auto ck = from.checkpoint();
  if (!ck) return ck.error();
  auto learner = store::restore_learner(assembly, from.settings(), *ck, fresh->steering(), from.path());
  if (!learner) return learner.error();
  kb = std::move(fresh);
  method = from.settings().method;
  hyper = from.settings().hyper;
  options.seed = from.settings().seed;
  ready = std::make_unique<learn::Learner>(std::move(learner).value());
  ready_progress = store::resume_progress(*ck, kb->steering());
  return std::nullopt;
}

void CheckpointSink::write(const learn::Learner& learner, std::uint64_t ticket, const learn::TrainingProgress& progress) {
  auto e = db->save_checkpoint(store::make_checkpoint(learner, ticket, progress));
  std::lock_guard lock(mutex);
  if (e) {
    error = std::move(e);
  } else {
    error.reset();
    ++written;
  }
}

Session::~Session() {
  if (trainer) trainer->stop();
}

void Session::start_trainer() {
  if (trainer) trainer->stop();
  TrainerSettings settings;
  settings.pace = options.pace;
  settings.budget_episodes = options.budget;
  const Assembly* a = &assembly;
  const auto hp = hyper;
  const auto m = method;
  const auto seed = options.seed;
  LearnerTrainer::Checkpoint checkpoint;
  if (db) {
    // The trainer thread gets its own connection to the same file.
    sink = std::make_shared<CheckpointSink>();
    auto own = store::Database::open(db->path(), store::Mode::ReadWrite, &assembly);
    if (own) {
      sink->db = std::make_unique<store::Database>(std::move(own).value());
      checkpoint = [s = sink](const learn::Learner& l, std::uint64_t t, const learn::TrainingProgress& p) {
        s->write(l, t, p);
      };
    } else {
      sink->error = own.error();
    }
  }
  // A resumed learner is already on the current constraints, with its visit counts: it is
  // not re-advised (that would reset the counts), and the trainer goes on with the stored
  // progress (an idle session stays idle).
  const bool restored = ready != nullptr;
  std::shared_ptr<learn::Learner> prepared(std::move(ready));
  std::optional<learn::TrainingProgress> progress;
  if (restored) progress = std::move(ready_progress);
  ready_progress.reset();
  trainer = std::make_unique<LearnerTrainer>(
      [a, hp, m, seed, prepared] {
        if (prepared) return std::make_unique<learn::Learner>(std::move(*prepared));
        return std::make_unique<learn::Learner>(*a, hp, m, seed);
      },
      settings, notify, std::move(checkpoint), std::move(progress));
  ticket = 0;
  if (!restored && !kb->steering().empty()) ticket = trainer->advise(kb->steering());
}

std::shared_ptr<const LearnerTrainer::Snapshot> Session::settle() const {
  auto snap = trainer->wait_settled(ticket, settle_wait);
  const bool settled = (snap->ticket >= ticket && snap->idle) || !snap->failure.empty();
  if (!settled && !interactive) unsettled = true;
  return snap;
}

CountQuery Session::count_query() const { return CountQuery{kb->predecessors(true, false), kb->predecessors(true, true)}; }

std::optional<CountPair> Session::counts() const {
  const CountQuery q = count_query();
  if (!interactive || options.json) return counter->wait(q);
  return counter->get(q);
}

std::optional<SequenceCount> Session::physical_count() const {
  if (!interactive || options.json) return counter->wait(physics_query(assembly)).both;
  if (auto c = counter->standing()) return c->both;
  return std::nullopt;
}

KnownCounts Session::known_counts() const {
  KnownCounts k;
  if (const auto c = counts_to_show()) {
    k.both = c->both;
    k.advice = c->advice;
  }
  k.physics = physical_count();
  return k;
}

std::optional<CountPair> Session::counts_to_show() const {
  const CountQuery q = count_query();
  if (!interactive || options.json) return counter->wait(q);
  // Small counts are made at once (CountWorker::quick); a larger one would not finish in
  // the time an answer may take, so it is owed.
  if (auto c = counter->get(q)) {
    if (count_owed && *count_owed == q) count_owed.reset();  // shown now, so not announced
    return c;
  }
  count_owed = q;
  return std::nullopt;
}

std::optional<std::string> Session::take_count_announcement() {
  if (!count_owed) return std::nullopt;
  if (!(*count_owed == count_query())) {  // the advice changed since: the next answer says it
    count_owed.reset();
    return std::nullopt;
  }
  auto c = counter->get(*count_owed);
  if (!c) return std::nullopt;
  count_owed.reset();
  return sequences_line(*c);
}

std::string Session::prompt() const {
  const auto snap = trainer->snapshot();
  const char* state = snap->ticket < ticket ? "adapting" : snap->converged ? "ready" : snap->idle ? "stuck" : "adapting";
  return fmt::format("heed [{}]> ", state);
}

Reply Session::handle_sentence(const std::string& raw, const std::string& line) {
  Reply r;
  const auto before = trainer->snapshot();
  Translation t;
  if (!pending && (asked || asked_set)) {  // a question of :ask waits: an answer in words, or it is dropped
    if (const auto word = answer_word(line)) return asked ? answer_question(raw, *word) : answer_set_question(raw, *word);
    asked.reset();
    asked_set.reset();
  } else if (!pending && answer_word(line)) {  // "yes" with no question waiting: not advice, not a failure
    r.text = "(no question is waiting for an answer: :ask puts one)";
    r.json = {{"input", raw}, {"ok", true}, {"kind", "chat"}, {"note", r.text}, {"notes", {r.text}}};
    return r;
  }
  if (!pending && asks_for_a_question(line)) return ask_command(CommandCall{raw, "ask", {}}, Reply{true, {}, {{"input", raw}, {"ok", true}, {"kind", "ask"}}, {}, false});
  if (!pending)
    if (const auto shown = watch_words(line))
      return show_command(CommandCall{raw, "show", trim(*shown)}, Reply{true, {}, {{"input", raw}, {"ok", true}, {"kind", "demonstration"}}, {}, false});
  if (pending && (line == "1" || line == "2")) {
    // The user picked one reading of an ambiguous sentence.
    t = pending->readings_to_pick[line == "1" ? 0 : 1];
    t.intent = pending->intent;
    t.retract = pending->retract;
    pending.reset();
  } else {
    pending.reset();
    t = dialogue->understand(line, *kb);
    pending_line = line;
  }
  if (t.intent == Intent::Question) {
    const auto sn = settle();
    const KnownCounts known = known_counts();
    const Answer a = repl::answer(t.question, *kb, &sn->plan.parts, &known);
    r.text = a.text;
    r.json = {{"input", raw}, {"ok", true}, {"kind", "question"}, {"question", true}, {"answer", a.text},
              {"answer_facts", a.json}};
    add_state(*this, *sn, r.json);
    return r;
  }
  if (t.intent == Intent::Chat) {
    const auto sn = trainer->snapshot();
    r.text = fmt::format("(no advice in this: {}; :help shows what I understand)",
                         t.error ? t.error->message : std::string("nothing to act on"));
    r.json = {{"input", raw}, {"ok", true}, {"kind", "chat"}, {"note", r.text}, {"notes", {r.text}}};
    add_state(*this, *sn, r.json);
    return r;
  }
  if (!t.ok && t.readings_to_pick.size() == 2 && interactive) {
    pending = t;
    r.text = t.error->message + "\n  type 1 or 2 to choose, or say it again in other words";
    r.json = {{"input", raw}, {"ok", true}, {"kind", "ambiguous"}};
    return r;
  }
  return take_translation(raw, t, pending_line);
}

Reply Session::take_translation(const std::string& raw, const Translation& t, const std::string& sentence) {
  Reply r;
  const auto before = trainer->snapshot();
  const KnowledgeBase kept = *kb;  // an operation that cannot be recorded leaves memory as it was
  // To say once that teaching is complete; on a big assembly only once :ask was used (the
  // closure of 500 parts is not free, and every answer there has 50 ms).
  const bool was_open = (asking_started || assembly.size() <= kAskAlways) && !open_pairs(ask_state()).empty();
  auto outcome = carry_out(t, *kb, sentence, static_cast<std::int64_t>(before->episodes));
  if (!outcome.ok()) {
    dialogue->refused();
    Reply f;
    f.ok = false;
    f.error = outcome_error(outcome);
    f.text = f.error->message;
    f.json = outcome_json(assembly, raw, outcome);  // the keys of heed translate --json
    add_state(*this, *trainer->snapshot(), f.json);
    return f;
  }
  if (db) {
    // Durability: committed before the answer; what cannot be recorded is not taken.
    for (AdviceId id : outcome.retracted)
      if (auto e = db->retract_advice(id, static_cast<std::int64_t>(before->episodes))) {
        *kb = kept;
        Reply f = failure(raw, Diagnostic{"", 0, 1, fmt::format("nothing was changed: {}", format_as(*e))});
        f.json["kind"] = "advice";
        return f;
      }
    if (outcome.added.id != 0)
      if (auto e = db->add_advice(*kb->find(outcome.added.id))) {
        // Not even as "retracted": :advice and :save must not show it. What was taken back
        // (and recorded) stays taken back, as on disk.
        *kb = kept;
        for (AdviceId id : outcome.retracted) kb->retract(id);
        Reply f = failure(raw, Diagnostic{"", 0, 1, fmt::format("the advice was not taken: {}", format_as(*e))});
        f.json["kind"] = "advice";
        if (!outcome.retracted.empty()) {
          ticket = trainer->advise(kb->steering());
          f.json["retracted"] = outcome.retracted;
        }
        return f;
      }
  }
  dialogue->accepted(outcome.translation);
  undone.clear();  // new advice: what :undo took back is no longer "the last" to redo
  ticket = trainer->advise(kb->steering());
  const auto snap = settle();
  std::string text = outcome.message();
  if (!text.empty() && text.back() != '\n') text += '\n';
  text += sequences_line(*this) + "\n" + plan_line(*this, *snap);
  const std::string done = was_open ? completion_line() : std::string();
  if (!done.empty()) text += "\n" + done;
  r.text = text;
  r.json = outcome_json(assembly, raw, outcome);  // the keys of heed translate --json
  if (!done.empty()) r.json["teaching_complete"] = true;
  add_state(*this, *snap, r.json);
  add_physical(*this, r.json);
  return r;
}

Reply Session::handle_line(const std::string& raw) {
  Reply r = answer(raw);
  // Every line's JSON carries the plan and the episode count (docs/repl.md): comments,
  // commands and failed lines too, as the trainer is now (settled before a piped line).
  if (!r.json.contains("plan")) add_state(*this, *trainer->snapshot(), r.json);
  if (r.json.value("kind", "") == "comment") return r;
  // A trainer whose thread failed trains no more: every answer says so, until :reset or
  // :load starts a new one. A piped answer given before the trainer settled depends on
  // timing: that answer says so and fails (so does :quit, for the exit status).
  std::string message;
  if (const auto snap = trainer->snapshot(); !snap->failure.empty() && !r.quit)
    message = fmt::format("the trainer stopped: {} (the advice is kept; :reset or :load starts it again)", snap->failure);
  else if (unsettled)
    message = fmt::format("the trainer did not settle within the {} s wall-clock guard: this answer depends on timing",
                          std::chrono::duration<double>(settle_wait).count());
  unsettled = false;
  if (message.empty()) return r;
  r.ok = false;
  r.json["ok"] = false;
  r.json["error"] = message;
  r.text = message;
  r.error = Diagnostic{"", 0, 1, message};
  return r;
}

Reply Session::answer(const std::string& raw) {
  const std::string line = trim(raw);
  Reply r;
  if (line.empty() || line.front() == '#') {
    r.json = {{"input", raw}, {"ok", true}, {"kind", "comment"}};
    return r;
  }

  if (line.front() != ':') return handle_sentence(raw, line);

  // ---- commands: one table (repl/commands.cpp) dispatches ----
  std::istringstream words(line.substr(1));
  CommandCall call{raw, {}, {}};
  words >> call.name;
  std::getline(words >> std::ws, call.arg);
  call.arg = trim(call.arg);
  r.json = {{"input", raw}, {"ok", true}, {"command", call.name}};
  const Command* command = find_command(call.name);
  if (command == nullptr) return command_error(raw, unknown_command(call.name));
  // A command given words it does not take changes nothing: ":reset now" is an error, not a reset.
  if (command->takes == Takes::Nothing && !call.arg.empty())
    return command_error(raw, fmt::format(":{} takes no argument, not '{}'", call.name, call.arg));
  return (this->*command->run)(call, std::move(r));
}

// :help: how to give advice in this assembly's words, and the commands (built once).
Reply Session::help_command(const CommandCall& /*call*/, Reply r) {
  if (help.empty()) help = help_text(assembly, *translator);  // built once, in this assembly's words
  r.text = help;
  r.json["help"] = r.text;
  return r;
}

// :quit (:q, :exit): leaves; Ctrl-D does the same.
Reply Session::quit_command(const CommandCall& /*call*/, Reply r) {
  r.quit = true;
  return r;
}

// :plan: the greedy plan with its primitive actions per part, and what it violates.
Reply Session::plan_command(const CommandCall& /*call*/, Reply r) {
  // On a terminal the plan as it is now (its line says whether it is still adapting): a
  // 500-part plan takes long enough to print without waiting for the trainer as well.
  const auto sn = interactive ? trainer->snapshot() : settle();
  std::string t = plan_line(*this, *sn) + "\n";
  nlohmann::json actions = nlohmann::json::array();
  std::size_t step = 0;
  PartIndex current = static_cast<PartIndex>(assembly.size());
  std::vector<std::string> current_actions;
  auto flush = [&] {
    if (current < assembly.size())
      t += fmt::format("  {:>2}. {:<14} {}\n", ++step, assembly.parts[current].id, fmt::join(current_actions, ", "));
    current_actions.clear();
  };
  for (auto [part, act] : sn->plan.actions) {
    if (part != current) {
      flush();
      current = part;
    }
    current_actions.emplace_back(to_string(act));
    actions.push_back({{"part", assembly.parts[part].id}, {"action", std::string(to_string(act))}});
  }
  flush();
  nlohmann::json violated = nlohmann::json::array();
  const auto traded = traded_wishes(*this, sn->plan, sn->plan.violated.size());
  for (const auto& c : sn->plan.violated) {
    const auto w = std::find_if(traded.begin(), traded.end(), [&](const TradedWish& x) { return x.wish == c; });
    if (w == traded.end())
      t += fmt::format("  violates {}\n", describe(assembly, c));
    else if (w->extra_seconds)
      t += fmt::format("  misses the soft wish {}: meeting it takes {:.1f} s more\n", describe(assembly, c), *w->extra_seconds);
    else
      t += fmt::format("  misses the soft wish {}, to save time\n", describe(assembly, c));
    violated.push_back(describe(assembly, c));
  }
  for (const auto& b : describe_physics_broken(assembly, sn->plan.physics_violated))
    t += fmt::format("  breaks the physics: {}\n", b);
  r.text = t;
  r.json["actions"] = actions;
  r.json["violated"] = violated;
  add_state(*this, *sn, r.json);
  return r;
}

// :status: episodes, method, epsilon, alpha, the recent violation rate and its sparkline.
Reply Session::status_command(const CommandCall& /*call*/, Reply r) {
  const auto sn = trainer->snapshot();
  r.text = fmt::format(
      "method {}, seed {}; {} training episodes, {} since the last advice; epsilon {}, alpha {:.3g}\n"
      "recent violation rate {:.1f}%  {}\n{}",
      learn::to_string(method), options.seed, sn->episodes, sn->episodes_since_advice, sn->epsilon, sn->alpha,
      100.0 * sn->violation_rate, sparkline(sn->rate_history),
      sn->converged     ? std::string("converged: the trainer idles until new advice")
      : sn->memory_full ? fmt::format("idle: the fitness tables reached their memory budget ({} MiB); new advice trains on",
                                      defaults::kMaxTableBytes >> 20)
      : sn->idle        ? std::string("idle: training budget spent")
                        : std::string("training"));
  r.json["method"] = std::string(learn::to_string(method));
  r.json["seed"] = options.seed;
  r.json["episodes_since_advice"] = sn->episodes_since_advice;
  r.json["epsilon"] = sn->epsilon;
  r.json["alpha"] = sn->alpha;
  r.json["violation_rate"] = sn->violation_rate;
  r.json["rate_history"] = sn->rate_history;
  r.json["idle"] = sn->idle;
  r.json["memory_full"] = sn->memory_full;
  if (db) {
    std::lock_guard lock(sink->mutex);
    r.text += fmt::format("\nsession database {}: {} checkpoint{} written by this run", db->path(), sink->written,
                          sink->written == 1 ? "" : "s");
    if (sink->error) r.text += fmt::format("\nwarning: the last checkpoint failed: {}", format_as(*sink->error));
    r.json["db"] = db->path();
    r.json["checkpoints_written"] = sink->written;
    if (sink->error) r.json["checkpoint_error"] = format_as(*sink->error);
  }
  add_state(*this, *sn, r.json);
  return r;
}

// :advice: the numbered advice history, retracted advice marked.
Reply Session::advice_command(const CommandCall& /*call*/, Reply r) {
  std::string t;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& a : kb->history()) {
    std::size_t in_force = 0;
    for (const auto& c : kb->constraints()) in_force += c.source == a.id ? 1 : 0;
    if (!a.free.empty())  // an answer "either way": no constraint
      t += fmt::format("  {:>2}. {}{}  (free: not asked again)\n", a.id, a.retracted ? "[retracted] " : "", a.text);
    else
      t += fmt::format("  {:>2}. {}{}  ({} constraint{}{})\n", a.id, a.retracted ? "[retracted] " : "", a.text,
                       a.constraints.size(), a.constraints.size() == 1 ? "" : "s",
                       a.retracted ? "" : fmt::format(", {} first given here", in_force));
    nlohmann::json item = {{"id", a.id},
                           {"sentence", a.text},
                           {"constraints", a.constraints.size()},
                           {"retracted", a.retracted},
                           {"episode", a.episode}};
    if (!a.retracted) item["in_force"] = in_force;
    if (!a.free.empty()) {
      nlohmann::json free = nlohmann::json::array();
      for (auto [x, y] : a.free) free.push_back({assembly.parts[x].id, assembly.parts[y].id});
      item["free"] = free;
    }
    list.push_back(std::move(item));
  }
  if (t.empty()) t = "no advice yet\n";
  r.text = t + fmt::format("{} part-level and {} action-level constraints in force", kb->part_constraint_count(),
                           kb->action_constraint_count());
  r.json["advice"] = list;
  r.json["part_constraints"] = kb->part_constraint_count();
  r.json["action_constraints"] = kb->action_constraint_count();
  return r;
}

// :undo [N]: retracts the last advice in force; ":undo N" means what it says, as ":forget N".
Reply Session::undo_command(const CommandCall& call, Reply r) {
  if (!call.arg.empty()) return forget_command(call, std::move(r));
  auto act = kb->active();
  if (act.empty()) return command_error(call.raw, "there is no advice to undo");
  const std::string text = act.back()->text;
  Reply done = retract_command(call, std::move(r), act.back()->id);
  if (done.ok) undone.push_back(text);
  return done;
}

// :redo: says again, as new advice, what the last :undo took back (so a database records it
// as any advice, and a contradiction with advice given since is refused as any would be).
Reply Session::redo_command(const CommandCall& call, Reply /*r*/) {
  if (undone.empty()) return command_error(call.raw, "there is nothing to redo (:redo gives again what :undo took back)");
  std::vector<std::string> rest = undone;
  const std::string text = rest.back();
  rest.pop_back();
  Reply again = handle_sentence(call.raw, text);
  undone = again.ok ? rest : std::vector<std::string>(undone);  // refused: still there to redo later
  if (again.ok) again.text = fmt::format("redone: \"{}\"\n{}", text, again.text);
  again.json["redone"] = text;
  return again;
}

// :forget N: retracts advice N (the numbers :advice shows).
Reply Session::forget_command(const CommandCall& call, Reply r) {
  AdviceId id = 0;
  try {
    std::size_t used = 0;
    const unsigned long v = std::stoul(call.arg, &used);
    if (used != call.arg.size() || v > UINT32_MAX) throw std::invalid_argument(call.arg);
    id = static_cast<AdviceId>(v);
  } catch (const std::exception&) {
    return command_error(call.raw, fmt::format(":{} needs the number of an advice (see :advice), not '{}'",
                                               call.name == "undo" ? "undo" : "forget", call.arg));
  }
  return retract_command(call, std::move(r), id);
}

Reply Session::retract_command(const CommandCall& call, Reply r, AdviceId id) {
  const KnowledgeBase kept = *kb;  // memory as it was, should the retraction not be recorded
  const Advice* adv = kb->find(id);
  if (adv == nullptr || !kb->retract(id))
    return command_error(call.raw, fmt::format("there is no advice {} in force (see :advice)", id));
  if (db)
    if (auto e = db->retract_advice(id, static_cast<std::int64_t>(trainer->snapshot()->episodes))) {
      *kb = kept;  // the trainer never saw the retraction
      return command_error(call.raw, fmt::format("nothing was retracted: it could not be recorded: {}", format_as(*e)));
    }
  ticket = trainer->advise(kb->steering());
  const auto sn = settle();
  r.text = fmt::format("retracted {}. \"{}\"\n{}\n{}", adv->id, adv->text, sequences_line(*this), plan_line(*this, *sn));
  r.json["retracted"] = id;
  r.json["retracted_sentence"] = adv->text;
  add_state(*this, *sn, r.json);
  add_physical(*this, r.json);
  return r;
}

// :why PART: the constraints, and the advice they came from, that place the part with id PART.
Reply Session::why_command(const CommandCall& call, Reply r) {
  auto p = part_named(assembly, call.arg);
  if (!p) {
    std::vector<std::string_view> all;
    for (const auto& part : assembly.parts) all.push_back(part.id);
    return command_error(call.raw, fmt::format(":why needs a part: its id ({}) or a name only one part has, not '{}'",
                                               fmt::join(all, ", "), call.arg));
  }
  std::string t;
  nlohmann::json reasons = nlohmann::json::array();
  for (const auto& c : kb->constraints()) {
    if (c.level == Constraint::Level::Part && c.before != *p && c.after != *p) continue;
    if (c.level == Constraint::Level::Action && c.part != *p) continue;
    const Advice* a = kb->find(c.source);
    const std::string why = a ? fmt::format("advice {}: \"{}\"", a->id, a->text) : "advice";
    t += fmt::format("  {}  ({})\n", describe(assembly, c), why);
    reasons.push_back({{"constraint", describe(assembly, c)}, {"advice", c.source}, {"physical", false}});
  }
  nlohmann::json physical = nlohmann::json::array();
  for (auto [b, af] : assembly.physical)
    if (b == *p || af == *p) {
      const std::string c = fmt::format("before({}, {})", assembly.parts[b].id, assembly.parts[af].id);
      t += fmt::format("  {}  (physical precedence)\n", c);
      reasons.push_back({{"constraint", c}, {"advice", nullptr}, {"physical", true}});
      physical.push_back({assembly.parts[b].id, assembly.parts[af].id});
    }
  const auto sn = trainer->snapshot();
  const auto pos = std::find(sn->plan.parts.begin(), sn->plan.parts.end(), *p);
  r.json["position"] = pos == sn->plan.parts.end() ? nlohmann::json(nullptr)
                                                   : nlohmann::json(pos - sn->plan.parts.begin() + 1);
  r.json["physical"] = physical;
  if (t.empty()) t = "  no advice mentions it: the agent places it where it is cheapest, in the fixed tie-breaking order\n";
  t += why_time(*this, sn->plan, *p, r.json);
  r.text = fmt::format("{} is {} in the current plan\n{}", call.arg,
                       pos == sn->plan.parts.end() ? std::string("not placed") : fmt::format("number {}", pos - sn->plan.parts.begin() + 1), t);
  r.json["part"] = call.arg;
  r.json["reasons"] = reasons;
  return r;
}

// :count: the sequences the advice leaves, and how many of them the physics allows.
Reply Session::count_command(const CommandCall& /*call*/, Reply r) {
  r.text = sequences_line(*this);
  if (const auto c = counts()) {
    put_count(r.json, "sequences", c->advice);
    put_count(r.json, "physical_sequences", c->both);
  } else {
    r.json["sequences"] = nullptr, r.json["sequences_kind"] = "counting";
    r.json["physical_sequences"] = nullptr, r.json["physical_sequences_kind"] = "counting";
  }
  return r;
}

// :graph [FILE]: the precedence graph by layers; FILE .dot/.gv writes DOT, .svg/.png/.pdf renders it.
Reply Session::graph_command(const CommandCall& call, Reply r) {
  const auto g = precedence_graph(*kb);
  if (call.arg.empty()) {
    r.text = render_text(assembly, g);
    r.json["graph"] = r.text;
    return r;
  }
  const std::string dot = render_dot(assembly, g);
  const std::string ext = std::filesystem::path(call.arg).extension().string();
  if (ext == ".dot" || ext == ".gv") {
    std::ofstream f(call.arg, std::ios::binary | std::ios::trunc);
    f << dot;
    f.close();
    if (!f) return command_error(call.raw, fmt::format("{}: cannot write the file", call.arg));
  } else if (ext == ".svg" || ext == ".png" || ext == ".pdf") {
    const std::string tmp = call.arg + ".dot.tmp";
    {
      std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
      f << dot;
      if (!f) return command_error(call.raw, fmt::format("{}: cannot write the file", call.arg));
    }
    const std::string command = fmt::format("dot -T{} '{}' -o '{}' 2>&1", ext.substr(1), tmp, call.arg);
    if (call.arg.find('\'') != std::string::npos) {
      std::filesystem::remove(tmp);
      return command_error(call.raw, "the file name must not contain a quote");
    }
    const int status = std::system(command.c_str());
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    if (status != 0) return command_error(call.raw, fmt::format("{}: Graphviz 'dot' failed (is graphviz installed?)", call.arg));
  } else {
    return command_error(call.raw, fmt::format("{}: the graph file must end in .dot, .svg, .png or .pdf", call.arg));
  }
  r.text = fmt::format("wrote the precedence graph to {}", call.arg);
  r.json["file"] = call.arg;
  return r;
}

// :reset: forgets all advice and starts a new agent (recorded first when there is a database).
Reply Session::reset_command(const CommandCall& call, Reply r) {
  undone.clear();
  asked.reset(), asked_set.reset(), matter.clear(), demos.clear(), ordered_answers = 0;
  // Stopped first: its last checkpoint goes in before the session is emptied. The learner
  // is kept until the reset is recorded: a reset that fails goes on training it.
  auto learner = trainer->take_learner();
  auto progress = trainer->released_progress();
  if (db)
    if (auto e = db->replace_session({}, std::nullopt, settings())) {
      ready = std::move(learner);
      ready_progress = std::move(progress);
      start_trainer();
      return command_error(call.raw, fmt::format("nothing was reset: {}", format_as(*e)));
    }
  kb = std::make_unique<KnowledgeBase>(assembly);
  ready.reset();
  ready_progress.reset();
  start_trainer();
  const auto sn = settle();
  r.text = "all advice forgotten; the agent starts again\n" + sequences_line(*this) + "\n" + plan_line(*this, *sn);
  add_state(*this, *sn, r.json);
  add_physical(*this, r.json);
  return r;
}

// :save FILE: copies the session (advice and learned values) into the new file FILE.
Reply Session::save_command(const CommandCall& call, Reply r) {
  if (call.arg.empty()) return command_error(call.raw, ":save needs the name of a new file, e.g. :save monday.heed");
  auto taken = std::make_shared<std::optional<store::Checkpoint>>();
  const std::uint64_t t = ticket;
  if (!trainer->with_learner([taken, t](const learn::Learner& l,
                                        const learn::TrainingProgress& p) { *taken = store::make_checkpoint(l, t, p); },
                             std::chrono::seconds(30)) ||
      !taken->has_value())
    return command_error(call.raw, "the trainer did not hand over its fitness values; nothing was saved");
  const auto st = settings();
  auto out = store::Database::open(call.arg, store::Mode::Create, &assembly, &st);
  if (!out) return command_error(call.raw, format_as(out.error()));
  if (auto e = out->replace_session(kb->history(), *taken, st)) return command_error(call.raw, format_as(*e));
  r.text = fmt::format("saved {} piece{} of advice and the fitness values after {} episodes to {}", kb->history().size(),
                       kb->history().size() == 1 ? "" : "s", (*taken)->state.episodes, call.arg);
  r.json["file"] = call.arg;
  r.json["advice"] = kb->history().size();
  r.json["saved_episodes"] = (*taken)->state.episodes;
  return r;
}

// :load FILE: replaces the session by the one stored in FILE (same assembly).
Reply Session::load_command(const CommandCall& call, Reply r) {
  undone.clear();
  asked.reset(), asked_set.reset(), matter.clear(), ordered_answers = 0;
  if (call.arg.empty()) return command_error(call.raw, ":load needs the name of a session file, e.g. :load monday.heed");
  auto in = store::Database::open(call.arg, store::Mode::ReadOnly, &assembly);
  if (!in) return command_error(call.raw, format_as(in.error()));
  // Check everything before the running session is touched.
  std::uint64_t stored_episodes = 0;  // what the file holds, reported as it is
  {
    KnowledgeBase probe(assembly);
    if (auto e = in->restore_into(probe)) return command_error(call.raw, format_as(*e));
    auto ck = in->checkpoint();
    if (!ck) return command_error(call.raw, format_as(ck.error()));
    if (*ck) stored_episodes = (*ck)->state.episodes;
    auto l = store::restore_learner(assembly, in->settings(), *ck, probe.steering(), call.arg);
    if (!l) return command_error(call.raw, format_as(l.error()));
  }
  trainer->stop();  // its last checkpoint goes in first, so it cannot overwrite the loaded one
  if (db) {
    auto advice = in->advice();
    auto ck = in->checkpoint();
    std::optional<Diagnostic> e;
    if (!advice) e = advice.error();
    else if (!ck) e = ck.error();
    else e = db->replace_session(*advice, *ck, in->settings());
    if (e) {
      if (auto back = adopt(*db)) {
        ready.reset();
        ready_progress.reset();
      }
      start_trainer();
      return command_error(call.raw, fmt::format("nothing was loaded: {}", format_as(*e)));
    }
  }
  if (auto e = adopt(*in)) {
    start_trainer();
    return command_error(call.raw, format_as(*e));
  }
  start_trainer();
  const auto sn = settle();
  r.text = fmt::format("loaded {} piece{} of advice and the fitness values after {} episodes from {}\n{}\n{}",
                       kb->history().size(), kb->history().size() == 1 ? "" : "s", stored_episodes, call.arg,
                       sequences_line(*this), plan_line(*this, *sn));
  r.json["file"] = call.arg;
  r.json["advice"] = kb->history().size();
  r.json["stored_episodes"] = stored_episodes;
  add_state(*this, *sn, r.json);
  add_physical(*this, r.json);
  return r;
}

// :pace N: N training episodes per second, 0 for full speed.
Reply Session::pace_command(const CommandCall& call, Reply r) {
  double v = -1;
  try {
    std::size_t used = 0;
    v = std::stod(call.arg, &used);
    if (used != call.arg.size()) v = -1;
  } catch (const std::exception&) {
  }
  if (!(v >= 0) || !valid_pace(v))
    return command_error(call.raw, fmt::format(":pace needs 0 (full speed), or between {} and {:.0f} episodes per second, not '{}'", kMinPace, kMaxPace, call.arg));
  options.pace = v;
  trainer->set_pace(v);
  r.text = v == 0 ? "training at full speed" : fmt::format("training at {} per second", counted(v, "episode"));
  r.json["pace"] = v;
  return r;
}
}  // namespace heed::repl
