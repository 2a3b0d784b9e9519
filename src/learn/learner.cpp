// The Learner: a value type over the MAXQ agent of agent.hpp, dense or hashed top table
// chosen once per assembly. The equations are in agent.hpp and docs/learning.md.
#include "heed/learn/learner.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <variant>

#include <fmt/format.h>

#include "agent.hpp"

namespace heed::learn {

struct Learner::Impl {
  AnyAgent agent;
};

namespace {
/// Words of a finished set in a stored top-level key: two up to 128 parts (the format of
/// every session stored before sets grew), then as many as the parts need.
std::size_t key_words(std::size_t parts) { return std::max<std::size_t>(2, (parts + 63) / 64); }

template <class F>
decltype(auto) visit(Learner::Impl& i, F&& f) { return std::visit(std::forward<F>(f), i.agent); }
template <class F>
decltype(auto) visit(const Learner::Impl& i, F&& f) { return std::visit(std::forward<F>(f), i.agent); }
}  // namespace

Expected<Learner> Learner::create(const Assembly& assembly, const Hyperparameters& hyper, Method method,
                                  std::uint64_t seed) {
  if (auto d = validate(hyper)) return *d;
  auto env = Environment::create(assembly, hyper.step_cap);
  if (!env) return env.error();
  if (uses_feedback(method) && assembly.reference.size() != assembly.size())
    return Diagnostic{assembly.source, 0, 0,
                      fmt::format("method {} needs the assembly's fully constrained reference sequence, and {} has none",
                                  to_string(method), assembly.name)};
  if (assembly.costs.present && hyper.gamma != 1.0)
    return Diagnostic{assembly.source, 0, 0,
                      fmt::format("{} has costs, and the learner minimises the expected time, which is not discounted: "
                                  "use gamma = 1 (not {})",
                                  assembly.name, hyper.gamma)};
  Common c;
  c.assembly = assembly;
  c.env = std::move(*env);
  c.costed = c.env.costed();
  if (c.costed && assembly.costs.noise > 0.0) c.env.draw_true_costs(seed);
  c.believed = c.env.estimates();
  c.hyper = hyper;
  c.method = method;
  c.rng.reseed(seed);
  c.policy = EpsilonGreedy(hyper.epsilon);
  // Before any advice: the physics when the learner knows it (else nothing, as in the paper).
  if (hyper.physics_known) c.compile_potential();
  else c.potential = Potential(assembly, {});
  c.tabulate_alpha();
  c.gamma_pow.assign(std::size_t{c.env.step_cap()} + 1, 1.0);
  for (std::size_t n = 1; n < c.gamma_pow.size(); ++n) c.gamma_pow[n] = c.gamma_pow[n - 1] * hyper.gamma;
  c.reference = assembly.reference;
  c.part_class = c.compute_classes(c.classes);
  std::vector<double> ret, own;
  for (std::size_t t = 0; t < c.env.parts(); ++t) ret.push_back(c.env.optimal_return(static_cast<PartIndex>(t)));
  if (c.costed) {
    // A lower bound on each part's seconds (its recipe, and its cheapest setup), from the
    // file's figures; the root's entry for t holds t's own setup (docs/learning.md, "Costs").
    const CostModel& m = c.env.estimates();
    for (std::size_t t = 0; t < c.env.parts(); ++t) {
      const auto pt = static_cast<PartIndex>(t);
      double least = m.setup(0, pt);
      for (std::size_t k = 1; k < m.contexts(); ++k) least = std::min(least, m.setup(static_cast<std::uint16_t>(k), pt));
      ret[t] = -(m.manipulation(pt) + least);
      own.push_back(-least);
    }
  }
  NeutralInit init = c.costed ? NeutralInit(std::move(ret), std::move(own)) : NeutralInit(std::move(ret));
  const std::size_t contexts = c.costed ? c.env.estimates().contexts() : 1;
  auto impl = std::make_unique<Impl>(Impl{[&]() -> AnyAgent {
    if (assembly.size() <= DenseTopTable::kMaxParts && hyper.gamma == 1.0)
      return AnyAgent(std::in_place_index<0>, std::move(c), DenseTopTable(init, contexts));
    HashedTopTable table(init);
    table.reserve(4096);
    return AnyAgent(std::in_place_index<1>, std::move(c), std::move(table));
  }()});
  return Learner(std::move(impl));
}

Learner::Learner(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Learner::Learner(const Assembly& assembly, const Hyperparameters& hyper, Method method, std::uint64_t seed) {
  auto l = create(assembly, hyper, method, seed);
  if (!l) throw std::invalid_argument(l.error().message);
  impl_ = std::move(l->impl_);
}

Learner::~Learner() = default;
Learner::Learner(Learner&&) noexcept = default;
Learner& Learner::operator=(Learner&&) noexcept = default;
Learner::Learner(const Learner& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
Learner& Learner::operator=(const Learner& o) {
  if (this != &o) impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}

void Learner::set_constraints(const KnowledgeBase& kb) { set_constraints(kb.steering()); }
void Learner::set_constraints(const std::vector<Constraint>& constraints) {
  visit(*impl_, [&](auto& a) { a.set_constraints(constraints); });
}
const std::vector<Constraint>& Learner::constraints() const {
  return visit(*impl_, [](const auto& a) -> const std::vector<Constraint>& { return a.common().constraints; });
}

EpisodeStats Learner::train_episode() {
  return visit(*impl_, [](auto& a) {
    EpisodeStats s = a.train();
    a.after_episode();
    return s;
  });
}

PlanSummary Learner::greedy_summary() const {
  return visit(*impl_, [](const auto& a) {
    // No value changed since the last episode's rollout (and no new constraints): the same plan.
    if (!a.common().dirty && a.common().have_signature) return a.common().last_summary;
    struct {
      void part(PartIndex) {}
      void action(PartIndex, Action) {}
    } none;
    return a.rollout(none);
  });
}

PlanSummary Learner::greedy_rollout() const {
  return visit(*impl_, [](const auto& a) {
    struct {
      void part(PartIndex) {}
      void action(PartIndex, Action) {}
    } none;
    return a.rollout(none);
  });
}

Plan Learner::greedy_plan() const {
  return visit(*impl_, [](const auto& a) {
    struct Sink {
      Plan* p;
      void part(PartIndex t) { p->parts.push_back(t); }
      void action(PartIndex t, Action x) { p->actions.emplace_back(t, x); }
    };
    Plan plan;
    const PlanSummary s = a.rollout(Sink{&plan});
    plan.steps = s.steps;
    plan.violations = s.violations;
    plan.complete = s.complete;
    plan.shortest = s.shortest;
    plan.seconds = s.seconds;
    plan.tradeoff_only = s.tradeoff_only;
    const auto& c = a.common();
    std::vector<int> pos(c.env.parts(), -1);
    for (std::size_t i = 0; i < plan.parts.size(); ++i) pos[plan.parts[i]] = static_cast<int>(i);
    for (const Constraint& k : c.constraints) {
      if (k.level != Constraint::Level::Part) continue;
      if (pos[k.after] >= 0 && (pos[k.before] < 0 || pos[k.before] > pos[k.after])) plan.violated.push_back(k);
    }
    for (const Constraint& k : physical_constraints(c.assembly))
      if (pos[k.after] >= 0 && (pos[k.before] < 0 || pos[k.before] > pos[k.after])) plan.physics_violated.push_back(k);
    return plan;
  });
}

std::uint64_t Learner::episodes() const { return visit(*impl_, [](const auto& a) { return a.common().episodes; }); }
bool Learner::converged(std::uint32_t k) const { return stable_episodes() >= k; }
std::uint64_t Learner::stable_episodes() const { return visit(*impl_, [](const auto& a) { return a.common().stable; }); }
bool Learner::costed() const { return visit(*impl_, [](const auto& a) { return a.common().costed; }); }
const CostModel& Learner::true_costs() const {
  return visit(*impl_, [](const auto& a) -> const CostModel& { return a.common().env.truth(); });
}
Method Learner::method() const { return visit(*impl_, [](const auto& a) { return a.common().method; }); }
const Hyperparameters& Learner::hyperparameters() const {
  return visit(*impl_, [](const auto& a) -> const Hyperparameters& { return a.common().hyper; });
}
std::size_t Learner::top_states() const { return visit(*impl_, [](const auto& a) { return a.top().size(); }); }
bool Learner::dense() const { return impl_->agent.index() == 0; }
std::size_t Learner::table_bytes() const {
  return visit(*impl_, [](const auto& a) { return a.top().memory_bytes() + a.low().memory_bytes(); });
}

std::optional<Diagnostic> Learner::set_epsilon(double epsilon) {
  Hyperparameters h = hyperparameters();
  h.epsilon = epsilon;
  if (auto d = validate(h)) return d;
  visit(*impl_, [&](auto& a) {
    a.common().hyper.epsilon = epsilon;
    a.common().policy = EpsilonGreedy(epsilon);
  });
  return std::nullopt;
}

std::optional<Diagnostic> Learner::set_omega(double omega) {
  Hyperparameters h = hyperparameters();
  h.omega = omega;
  if (auto d = validate(h)) return d;
  visit(*impl_, [&](auto& a) {
    a.common().hyper.omega = omega;
    a.common().tabulate_alpha();
  });
  return std::nullopt;
}

double Learner::current_alpha() const {
  return visit(*impl_, [](const auto& a) {
    const auto& c = a.common();
    TopState s;
    const std::uint32_t slot = a.top().find(c.key(s));
    if (slot == kNoSlot) return 1.0;
    const double* row = a.top().values(slot);
    const auto t = argmax_ordered(c.env.all(), [&](std::size_t i) { return a.top_decision(row, slot, s, static_cast<PartIndex>(i)); });
    const std::uint32_t n = a.top().counts(slot)[t] + 1;
    return c.alpha[std::min<std::size_t>(n, kAlphaTable - 1)];
  });
}

LearnerState Learner::export_state() const {
  return visit(*impl_, [](const auto& a) {
    const auto& c = a.common();
    LearnerState st;
    st.method = c.method;
    st.hyper = c.hyper;
    st.episodes = c.episodes;
    st.rng = c.rng.state();
    st.parts = static_cast<std::uint32_t>(c.env.parts());
    const auto& top = a.top();
    for (std::uint32_t s = 0; s < top.size(); ++s) {
      const TopKey k = top.key(s);
      for (std::size_t w = 0; w < key_words(c.env.parts()); ++w) st.top_keys.push_back(k.finished.word(w));
      st.top_keys.push_back(k.record);
      st.top_values.insert(st.top_values.end(), top.values(s), top.values(s) + c.env.parts());
      st.top_counts.insert(st.top_counts.end(), top.counts(s), top.counts(s) + c.env.parts());
    }
    st.low_contexts = static_cast<std::uint32_t>(a.low().contexts());
    st.low_classes = static_cast<std::uint32_t>(a.low().classes());
    st.part_class = c.part_class;
    st.low_values = a.low().raw_values();
    st.low_counts = a.low().raw_counts();
    return st;
  });
}

std::optional<Diagnostic> Learner::import_state(const LearnerState& st) {
  return visit(*impl_, [&](auto& a) -> std::optional<Diagnostic> {
    auto& c = a.common();
    auto bad = [](std::string m) { return Diagnostic{"", 0, 0, std::move(m)}; };
    const std::size_t n = c.env.parts();
    if (st.method != c.method) return bad("the stored state is for another learning method");
    if (st.parts != n) return bad(fmt::format("the stored state has {} parts, the assembly {}", st.parts, n));
    if (st.hyper.gamma != c.hyper.gamma) return bad("the stored state was learned with another gamma");
    const std::size_t stride = key_words(n) + 1;
    const std::size_t slots = st.top_keys.size() / stride;
    if (st.top_keys.size() % stride != 0 || st.top_values.size() != slots * n || st.top_counts.size() != slots * n)
      return bad("the stored top-level table is malformed");
    // At least one low-level context (exactly one without feedback): training reads it.
    if (st.low_contexts == 0 || (!c.feedback() && st.low_contexts != 1))
      return bad("the stored low-level table has no context to train in");
    if (st.part_class != c.part_class || st.low_classes != c.classes ||
        st.low_values.size() != std::size_t{st.low_contexts} * c.classes * kLowStates * kRow ||
        st.low_counts.size() != st.low_values.size())
      return bad("the stored low-level table does not match the assembly and constraints");
    for (std::size_t i = 0; i < slots; ++i) {
      TopKey k;
      for (std::size_t w = 0; w + 1 < stride; ++w)
        for (std::size_t b = 0; b < 64; ++b)
          if ((st.top_keys[stride * i + w] >> b) & 1U) k.finished.insert(64 * w + b);
      if (!k.finished.subset_of(c.env.all())) return bad("the stored top-level table names parts the assembly lacks");
      k.record = st.top_keys[stride * i + stride - 1];
      if constexpr (requires { a.top().contexts(); }) {
        if (k.record >= a.top().contexts()) return bad("the stored top-level table names a context the assembly lacks");
      }
      const std::uint32_t s = a.top().slot(k);
      std::copy_n(&st.top_values[i * n], n, a.top().values(s));
      std::copy_n(&st.top_counts[i * n], n, a.top().counts(s));
    }
    a.low().set_shape(st.low_contexts, c.classes);
    a.low().raw_values() = st.low_values;
    a.low().raw_counts() = st.low_counts;
    if (c.feedback()) a.low().ensure_contexts(a.top().size(), c.fresh);
    a.refresh_v0();
    c.episodes = st.episodes;
    c.rng.set_state(st.rng);
    c.hyper.omega = st.hyper.omega;
    c.hyper.epsilon = st.hyper.epsilon;
    c.policy = EpsilonGreedy(c.hyper.epsilon);
    c.tabulate_alpha();
    c.dirty = true;
    c.have_signature = false;
    c.stable = 0;
    return std::nullopt;
  });
}

Expected<Learner> restore_learner(const Assembly& assembly, Method method, const Hyperparameters& hyper,
                                  std::uint64_t seed, const LearnerState* state,
                                  const std::vector<Constraint>& trained_for,
                                  const std::vector<Constraint>& current, const std::string& source) {
  auto l = Learner::create(assembly, hyper, method, seed);
  if (!l) return Diagnostic{source, 0, 0, l.error().message};
  if (state == nullptr) {
    l->set_constraints(current);
    return l;
  }
  l->set_constraints(trained_for);
  if (auto d = l->import_state(*state))
    return Diagnostic{source, 0, 0, fmt::format("the stored fitness tables do not fit the learner: {}", d->message)};
  // Which advice a constraint came from does not change what the learner learns.
  const auto same = [](Constraint a, const Constraint& b) {
    a.source = b.source;
    return a == b;
  };
  if (!std::equal(current.begin(), current.end(), trained_for.begin(), trained_for.end(), same))
    l->set_constraints(current);
  return l;
}

}  // namespace heed::learn
