#pragma once
// The MAXQ-0 agent with dynamic PBRS at both levels (docs/learning.md has the equations as
// written here): Root -> ChooseObject(t) -> Manipulate(t) -> primitives, one template over
// the top-level table (dense or hashed). Private to heed_learn: Learner (learner.cpp) is its
// public face.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "heed/learn/environment.hpp"
#include "heed/learn/learner.hpp"
#include "policy.hpp"
#include "rng.hpp"
#include "tables.hpp"
#include "heed/potential.hpp"

namespace heed::learn {

inline constexpr std::size_t kAlphaTable = 1U << 16;  // alpha for n >= this stays at alpha(kAlphaTable - 1)
inline constexpr std::size_t kRow = LowTable::kRow;

/// Everything a learning run needs that does not depend on the table type.
struct Common {
  Assembly assembly;
  Environment env;
  Hyperparameters hyper;
  Method method = Method::Improved;
  Rng rng;
  EpsilonGreedy policy;
  std::vector<Constraint> constraints;
  Potential potential;
  std::vector<double> alpha;      // alpha[n] = 1 / n^omega
  std::vector<double> gamma_pow;  // gamma^N, N <= step cap
  std::vector<PartIndex> reference;
  std::vector<std::uint16_t> part_class;  // learner's low-level class of each part
  std::size_t classes = 0;
  std::vector<double> fresh;  // one low-level context as initialised
  std::uint64_t episodes = 0;
  std::uint64_t stable = 0;
  std::uint64_t last_signature = 0;
  PlanSummary last_summary;  // the rollout after_episode() made; current while !dirty && have_signature
  bool have_signature = false;
  bool last_valid = false;
  bool dirty = true;
  bool costed = false;  // the assembly has costs: rewards are seconds, the state has a context
  double hard_floor = 0.0;  // with costs: a penalty below this violates soft wishes only
  // The improved method with costs on a dense table plans with a model of the cell: the
  // file's figures, replaced by what it measures (docs/learning.md, "Costs").
  bool plans = false;
  CostModel believed;
  struct Observed {
    std::array<double, kActionCount> seconds{};
    std::array<std::uint32_t, kActionCount> count{};
    double move_distance = 0.0, move_seconds = 0.0;      // setups without a tool change
    double change_distance = 0.0, change_seconds = 0.0;  // setups with one
    std::uint32_t changes = 0;
  } observed;

  /// The figures the observations give (the believed ones where nothing was observed):
  /// durations per action, then the tool change and the speed.
  struct Figures {
    std::array<double, kActionCount> duration{};
    double tool_change = 0.0, speed = 0.0;
  };
  Figures measured() const {
    Figures f;
    for (Action a : kAllActions) {
      const auto i = static_cast<std::size_t>(a);
      f.duration[i] = observed.count[i] > 0 ? observed.seconds[i] / observed.count[i] : believed.action(a);
    }
    f.speed = observed.move_distance > 0.0 && observed.move_seconds > 0.0 ? observed.move_distance / observed.move_seconds
                                                                          : believed.speed();
    f.tool_change = believed.tool_change_seconds();
    if (observed.changes > 0)
      f.tool_change = std::max(
          0.0, (observed.change_seconds - (f.speed > 0.0 ? observed.change_distance / f.speed : 0.0)) / observed.changes);
    return f;
  }
  static bool differs(double a, double b) { return std::abs(a - b) > 1e-9 * std::max(1.0, std::abs(b)); }
  bool believed_differs(const Figures& f) const {
    for (Action a : kAllActions)
      if (differs(f.duration[static_cast<std::size_t>(a)], believed.action(a))) return true;
    return differs(f.tool_change, believed.tool_change_seconds()) || differs(f.speed, believed.speed());
  }

  bool feedback() const { return uses_feedback(method); }
  bool improved() const { return method == Method::Improved; }
  double w() const { return hyper.weight; }

  void tabulate_alpha() {
    alpha.assign(kAlphaTable, 1.0);
    for (std::size_t n = 1; n < kAlphaTable; ++n) alpha[n] = 1.0 / std::pow(static_cast<double>(n), hyper.omega);
  }
  double next_alpha(std::uint32_t& count) {
    if (count != 0xffffffffU) ++count;
    return alpha[std::min<std::size_t>(count, kAlphaTable - 1)];
  }
  TopKey key(const TopState& s) const {
    if (costed) return TopKey{s.finished, s.context};
    return TopKey{s.finished, hyper.gamma < 1.0 && hyper.sticky_violations ? std::bit_cast<std::uint64_t>(s.violated_weight) : 0};
  }
  /// What the potential is compiled from: the constraints, and the physics when the learner
  /// knows it (always with costs: a time-optimal order must stay buildable). With costs, hard
  /// constraints are weighted so that one violation costs more than any order can save and
  /// than every soft wish together (a power of two: weights stay exact sums); `hard_floor` is
  /// then w x the lightest hard weight, so that a plan whose penalty is below it violates
  /// soft wishes only.
  struct Shaping {
    std::vector<Constraint> constraints;
    double hard_floor = 0.0;
  };
  Shaping shaping(const std::vector<Constraint>& cs) const {
    if (!costed && !hyper.physics_known) return {cs, 0.0};
    double floor = 0.0;
    double scale = 1.0;
    if (costed) {
      const double saving = std::max(env.estimates().max_saving(), env.truth().max_saving());
      double soft = 0.0, lightest = 1.0;
      for (const Constraint& k : cs) (k.soft ? soft += k.weight : lightest = std::min(lightest, k.weight));
      while (w() * scale * lightest < w() + w() * soft + saving) scale *= 2.0;
      floor = w() * scale * lightest;
    }
    std::vector<Constraint> out;
    for (Constraint k : cs) {
      if (!k.soft) k.weight *= scale;
      out.push_back(k);
    }
    for (const Constraint& p : physical_constraints(assembly)) {
      const bool dup = std::any_of(cs.begin(), cs.end(), [&](const Constraint& k) {
        return !k.soft && k.level == Constraint::Level::Part && k.before == p.before && k.after == p.after;
      });
      if (dup) continue;
      Constraint k = p;
      k.weight = scale;
      out.push_back(k);
    }
    return {std::move(out), floor};
  }
  void compile_potential() {
    Shaping sh = shaping(constraints);
    potential = Potential(assembly, sh.constraints);
    hard_floor = sh.hard_floor;
  }
  /// Look-ahead advice on the top level (improved): the shaping of finishing t in s,
  /// gamma^len * Phi(s') - Phi(s), known before acting.
  double lookahead(const TopState& s, PartIndex t) const {
    if (hyper.gamma == 1.0 && hyper.sticky_violations) return -w() * potential.newly_violated_weight(s.finished, t);
    return gamma_pow[env.recipe_length(t)] * finish(s, t).phi() - s.phi();
  }
  TopState finish(const TopState& s, PartIndex t) const {
    TopState n = s;
    n.finished.insert(t);
    if (costed) n.context = env.estimates().context_after(t);
    if (hyper.sticky_violations) {
      n.violated += static_cast<std::uint32_t>(potential.newly_violated(s.finished, t));
      n.violated_weight += w() * potential.newly_violated_weight(s.finished, t);
    } else {
      n.violated = static_cast<std::uint32_t>(potential.violated(n.finished));
      n.violated_weight = -w() * potential.phi(n.finished);
    }
    return n;
  }
  bool low_violated(PartIndex t, std::uint8_t low) const { return potential.low_violated(t, low); }

  /// Learner classes: parts with the same recipe and the same action-level potential share
  /// Manipulate's table, so that their values are exactly equal (exact top-level ties).
  std::vector<std::uint16_t> compute_classes(std::size_t& count) const {
    std::vector<std::uint16_t> cls(env.parts());
    if (feedback()) {  // rewards depend on the part (is it the next reference part?)
      for (std::size_t t = 0; t < env.parts(); ++t) cls[t] = static_cast<std::uint16_t>(t);
      count = env.parts();
      return cls;
    }
    std::vector<PartIndex> reps;
    for (std::size_t t = 0; t < env.parts(); ++t) {
      auto same = [&](PartIndex r) {
        if (env.recipe_class(r) != env.recipe_class(static_cast<PartIndex>(t))) return false;
        for (std::uint8_t s = 0; s < kLowStates; ++s) {
          if (potential.phi_low(r, s) != potential.phi_low(static_cast<PartIndex>(t), s)) return false;
          for (Action a : kAllActions)
            if (potential.phi_low_action(r, s, a) != potential.phi_low_action(static_cast<PartIndex>(t), s, a)) return false;
        }
        return true;
      };
      auto it = std::find_if(reps.begin(), reps.end(), same);
      cls[t] = static_cast<std::uint16_t>(it - reps.begin());
      if (it == reps.end()) reps.push_back(static_cast<PartIndex>(t));
    }
    count = reps.size();
    return cls;
  }

  /// Initial low-level values of one context: 0 (the paper), or for the improved method the
  /// exact values of the known recipe model (dynamic programming along the chain).
  std::vector<double> make_fresh() const {
    std::vector<double> f(classes * kLowStates * kRow, 0.0);
    if (!improved()) return f;
    for (std::size_t t = 0; t < env.parts(); ++t) {
      const std::size_t c = part_class[t];
      const auto pt = static_cast<PartIndex>(t);
      std::vector<std::uint8_t> chain{kLowDefault};
      while (env.low(pt, chain.back()).next != kNoAction) chain.push_back(env.low(pt, chain.back()).after);
      double v_next = 0.0;  // V*(finished) = 0
      const CostModel& m = believed;  // the file's figures, or what was measured: what the method plans with
      for (std::size_t k = chain.size() - 1; k-- > 0;) {
        const std::uint8_t s = chain[k];
        const LowInfo& i = env.low(pt, s);
        double q_next = (i.finishes ? 0.0 : -1.0) + hyper.gamma * v_next;
        if (costed) {  // gamma = 1; a failed Assemble stays in s: V(s) = V(s') - d / (1 - p)
          const auto next = static_cast<Action>(i.next);
          q_next = v_next - (next == Action::Assemble ? m.action(next) / (1.0 - m.failure(pt)) : m.action(next));
        }
        double* row = &f[(c * kLowStates + s) * kRow];
        for (std::size_t a = 0; a < kActionCount; ++a)
          if ((i.legal >> a) & 1U) {
            const double wasted = costed ? -m.action(static_cast<Action>(a)) : -1.0;
            row[a] = a == i.next ? q_next : wasted + hyper.gamma * q_next;
          }
        v_next = q_next;
      }
    }
    return f;
  }
};

template <TopTable Table>
class Agent {
 public:
  Agent(Common c, Table table) : c_(std::move(c)), top_(std::move(table)), low_(c_.classes, kLowStates) {
    init_low();
    if (c_.costed) {
      c_.plans = c_.improved() && std::is_same_v<Table, DenseTopTable>;
      c_.compile_potential();
      if (c_.plans) model_init();
      else completion_init();
    }
  }

  /// The model-based method after an episode: when the measured figures differ from the
  /// believed ones, plan again with them (Manipulate's values and the root's).
  void replan_if_measured() {
    const Common::Figures f = c_.measured();
    if (!c_.believed_differs(f)) return;
    c_.believed = c_.believed.with_figures(f.duration, f.tool_change, f.speed);
    c_.fresh = c_.make_fresh();
    std::copy(c_.fresh.begin(), c_.fresh.end(), low_.values(low_.row(0, 0, 0)));
    refresh_v0();
    model_init();
    c_.dirty = true;
  }

  /// The improved method with costs plans with the file's figures: C(root, s, t) is set to the
  /// exact completion values of the estimated model under the current potential (dynamic
  /// programming over every finished set and context, from the full set down), so that the
  /// initial values are a fixed point of the updates when the estimates are true. Dense
  /// tables only (at most 12 parts); beyond, the neutral values stay and the method learns.
  void model_init() { dynamic_init(true); }
  /// The other methods with costs: C(root, s, t) = the optimal completion of the task as the
  /// file describes it (its figures and its physics, Manipulate as the recipe's expected
  /// time) without any advice: the neutral value of docs/learning.md, now that the order
  /// matters. Dense tables only; beyond, the lower bound of NeutralInit stays.
  void completion_init() { dynamic_init(false); }
  void dynamic_init(bool shaped) {
    if constexpr (std::is_same_v<Table, DenseTopTable>) {
      if (!c_.costed || (shaped && !c_.plans)) return;
      const std::size_t n = c_.env.parts();
      const std::size_t k = top_.contexts();
      const CostModel& m = c_.believed;
      const std::size_t sets = std::size_t{1} << n;
      const Potential physics(c_.assembly, c_.shaping({}).constraints);  // unshaped: the physics only
      std::vector<double> v(sets * k, 0.0);
      for (std::size_t f = sets; f-- > 0;) {
        TopState s;
        for (std::size_t i = 0; i < n; ++i)
          if ((f >> i) & 1U) s.finished.insert(i);
        if (!c_.hyper.sticky_violations) s.violated_weight = -c_.w() * c_.potential.phi(s.finished);
        for (std::size_t ctx = 0; ctx < k; ++ctx) {
          if (f == sets - 1) continue;
          s.context = static_cast<std::uint16_t>(ctx);
          double* row = top_.values(top_.slot(c_.key(s)));
          double best = 0.0;
          bool first = true;
          for (std::size_t i = 0; i < n; ++i) {
            if ((f >> i) & 1U) continue;
            const auto t = static_cast<PartIndex>(i);
            const double after = v[(f | (std::size_t{1} << i)) * k + m.context_after(t)];
            if (shaped) {  // the look-ahead advice holds this transition's shaping
              row[t] = -m.setup(s.context, t) + after;
            } else {       // C holds it (irl-pbrs's shaping is learned in C)
              row[t] = -c_.w() * physics.newly_violated_weight(s.finished, t) + -m.setup(s.context, t) + after;
            }
            const double q = shaped ? top_decision(row, 0, s, t) : row[t] - m.manipulation(t);
            if (first || q > best) {
              best = q;
              first = false;
            }
          }
          v[f * k + ctx] = best;
        }
      }
    }
  }

  Common& common() { return c_; }
  const Common& common() const { return c_; }
  Table& top() { return top_; }
  const Table& top() const { return top_; }
  LowTable& low() { return low_; }
  const LowTable& low() const { return low_; }

  void init_low() {
    low_.clear();
    low_.set_shape(0, c_.classes);
    c_.fresh = c_.make_fresh();
    low_.ensure_contexts(c_.feedback() ? std::max<std::size_t>(top_.size(), 1) : 1, c_.fresh);
    refresh_v0();
  }

  /// The cache of every row's greedy action and value, argmax_ordered over the legal actions
  /// of Q(s, .), in context 0 (every method but the feedback baselines, whose context is the
  /// top-level slot): V(Manipulate(t), s) becomes one load. Call after any change of the
  /// low-level table other than update_low().
  void refresh_v0() {
    const std::size_t rows = c_.classes * kLowStates;
    best_v_.assign(rows, 0.0);
    best_a_.assign(rows, 0);
    legal_.assign(rows, 0);
    low_greedy_changed_ = true;
    if (c_.feedback()) return;
    for (std::size_t t = 0; t < c_.env.parts(); ++t)
      for (std::uint8_t l = 0; l < kLowStates; ++l)
        legal_[std::size_t{c_.part_class[t]} * kLowStates + l] = c_.env.low(static_cast<PartIndex>(t), l).legal;
    for (std::size_t r = 0; r < rows; ++r) refresh_row(r, low_.values(r * kRow));
  }
  void refresh_row(std::size_t r, const double* row) {
    const auto a = static_cast<std::uint8_t>(argmax_ordered(static_cast<std::uint64_t>(legal_[r]), [&](std::size_t i) { return row[i]; }));
    if (best_a_[r] != a) low_greedy_changed_ = true;
    best_a_[r] = a;
    best_v_[r] = row[a];
  }

  void set_constraints(std::vector<Constraint> cs) {
    c_.constraints = std::move(cs);
    c_.compile_potential();
    std::size_t count = 0;
    auto cls = c_.compute_classes(count);
    if (cls != c_.part_class) {  // re-map Manipulate's tables, keeping each part's values
      LowTable old = std::move(low_);
      const auto old_cls = c_.part_class;
      c_.part_class = cls;
      c_.classes = count;
      low_ = LowTable(count, kLowStates);
      c_.fresh = c_.make_fresh();
      low_.ensure_contexts(old.contexts(), c_.fresh);
      for (std::size_t ctx = 0; ctx < old.contexts(); ++ctx)
        for (std::size_t t = 0; t < c_.env.parts(); ++t)
          for (std::uint8_t s = 0; s < kLowStates; ++s)
            std::copy_n(old.values(old.row(ctx, old_cls[t], s)), kRow, low_.values(low_.row(ctx, cls[t], s)));
    }
    refresh_v0();
    model_init();
    top_.reset_counts();
    low_.reset_counts();
    c_.dirty = true;
    c_.have_signature = false;
    c_.stable = 0;
  }

  // ---- values ----------------------------------------------------------------------
  std::size_t ctx_of(std::uint32_t slot) const { return c_.feedback() ? slot : 0; }
  const double* low_row(std::uint32_t slot, PartIndex t, std::uint8_t s) const {
    if (c_.feedback() && (slot == kNoSlot || slot >= low_.contexts()))
      return &c_.fresh[(std::size_t{c_.part_class[t]} * kLowStates + s) * kRow];
    return low_.values(low_.row(ctx_of(slot), c_.part_class[t], s));
  }
  /// V(Manipulate(t), s): the best legal low-level value (unshaped by look-ahead advice).
  double low_value(const double* row, std::uint8_t legal) const {
    return row[argmax_ordered(static_cast<std::uint64_t>(legal), [&](std::size_t a) { return row[a]; })];
  }
  double low_decision(const double* row, PartIndex t, std::uint8_t s, std::size_t a) const {
    if (c_.improved()) return row[a] + c_.w() * c_.potential.phi_low_action(t, s, static_cast<Action>(a));
    return row[a];
  }
  /// V(Manipulate(t), initial): cached per class in context 0.
  double v0(std::uint32_t slot, PartIndex t) const {
    if (!c_.feedback()) return best_v_[std::size_t{c_.part_class[t]} * kLowStates];
    return low_value(low_row(slot, t, kLowDefault), c_.env.low(t, kLowDefault).legal);
  }
  /// Q(root, s, t) = V(Manipulate(t), initial) + C(root, s, t) [+ look-ahead advice].
  double top_decision(const double* c_row, std::uint32_t slot, const TopState& s, PartIndex t) const {
    double q = v0(slot, t) + c_row[t];
    if (c_.improved()) q += c_.lookahead(s, t);
    return q;
  }
  /// top_decision() of every unfinished part into q[t]; returns their argmax_ordered.
  std::size_t top_decisions(const double* c_row, std::uint32_t slot, const TopState& s, double* q) const {
    const PartSet avail = c_.env.all() - s.finished;
    std::size_t best = 0;
    double best_v = 0.0;
    bool first = true;
    avail.for_each([&](std::size_t i) {
      const double v = top_decision(c_row, slot, s, static_cast<PartIndex>(i));
      q[i] = v;
      if (first || v > best_v) {
        best = i;
        best_v = v;
        first = false;
      }
    });
    return best;
  }
  void update(double& q, std::uint32_t& count, double target) {
    const double alpha = c_.next_alpha(count);
    const double before = q;
    q += alpha * (target - q);
    if (q != before) c_.dirty = true;
  }
  /// update() of Manipulate's Q(s, a) in row `row` of class `cls` in low state `low`,
  /// keeping the V(Manipulate, initial) cache exact.
  void update_low(double* row, std::uint32_t* counts, std::size_t a, double target, std::size_t cache_row) {
    const double alpha = c_.next_alpha(counts[a]);
    const double before = row[a];
    row[a] += alpha * (target - row[a]);
    if (row[a] != before) {
      c_.dirty = true;
      if (!c_.feedback()) refresh_row(cache_row, row);
    }
  }

  std::uint32_t top_slot(const TopState& s) {
    const std::uint32_t slot = top_.slot(c_.key(s));
    if (c_.feedback() && slot >= low_.contexts()) low_.ensure_contexts(top_.size(), c_.fresh);
    return slot;
  }

  // ---- one training episode ---------------------------------------------------------
  EpisodeStats train() {
    EpisodeStats st;
    const Environment& env = c_.env;
    const double gamma = c_.hyper.gamma;
    const double w = c_.w();
    const bool fb = c_.feedback();
    const bool fbws = c_.method == Method::IrlFbws;
    const bool pbrs = c_.method == Method::IrlPbrs;
    const bool improved = c_.improved();
    const bool action_advice = improved && c_.potential.has_action_constraints();
    const bool costed = c_.costed;
    const bool plans = c_.plans;  // values come from the model: measure, do not update
    auto& obs = c_.observed;
    const std::uint32_t cap = env.step_cap();
    std::size_t ref_k = 0;
    TopState s;
    std::uint32_t slot = top_slot(s);
    // Decision values of the current state's unfinished parts: computed once per state (the
    // update target of the previous root transition is their maximum, and nothing between
    // that and the next choice changes them).
    std::array<double, kMaxParts> q;
    std::size_t q_best = top_decisions(top_.values(slot), slot, s, q.data());
    while (s.finished != env.all() && st.steps < cap) {
      const PartSet avail = env.all() - s.finished;
      const auto t = static_cast<PartIndex>(c_.policy.select_known(avail, [&] { return q_best; }, c_.rng));
      const std::uint16_t cls = c_.part_class[t];
      const std::size_t ctx = ctx_of(slot);
      const bool right_part = fb && ref_k < c_.reference.size() && c_.reference[ref_k] == t;
      // With costs, the setup before t (travel, tool change): the reward of the root's choice.
      const double setup = costed ? -env.truth().setup(s.context, t) : 0.0;
      const std::uint64_t fails = costed ? env.failure_threshold(t) : 0;
      if (costed) st.ret += setup;
      if (plans) {
        const double d = c_.believed.distance(s.context, t);
        if (c_.believed.tool_change(s.context, t)) {
          obs.change_distance += d;
          obs.change_seconds -= setup;
          ++obs.changes;
        } else if (d > 0.0) {
          obs.move_distance += d;
          obs.move_seconds -= setup;
        }
      }
      // ---- Manipulate(t) ----
      // Rows of (ctx, cls, low) for low = 0..kLowStates-1 are contiguous.
      double* const rows = low_.values(low_.row(ctx, cls, 0));
      std::uint32_t* const row_counts = low_.counts(low_.row(ctx, cls, 0));
      const LowInfo* const info = &env.low(t, 0);
      const std::size_t cache = std::size_t{cls} * kLowStates;  // rows of the greedy cache (!fb)
      std::uint8_t low = kLowDefault;
      std::uint32_t n_steps = 0;
      bool finished = false;
      while (st.steps < cap) {
        const LowInfo& li = info[low];
        double* const row = rows + std::size_t{low} * kRow;
        std::uint32_t* const counts = row_counts + std::size_t{low} * kRow;
        const auto legal = static_cast<std::uint64_t>(li.legal);
        auto a = static_cast<std::uint8_t>(c_.policy.select_known(legal, [&]() -> std::size_t {
          if (action_advice) return argmax_ordered(legal, [&](std::size_t i) { return low_decision(row, t, low, i); });
          if (!fb) return best_a_[cache + low];
          return argmax_ordered(legal, [&](std::size_t i) { return row[i]; });
        }, c_.rng));
        if (fbws && !(right_part && a == li.next)) {
          // The human says "wrong" (feedback on the proposed action, which is not executed)
          // and suggests a valid next action, or a random one when none is valid.
          ++st.interactions;
          update(row[a], counts[a], -1.0 - c_.hyper.feedback + gamma * low_value(row, li.legal));
          a = right_part ? li.next
                         : static_cast<std::uint8_t>(nth_member(static_cast<std::uint64_t>(li.legal),
                                                                c_.rng.below(member_count(static_cast<std::uint64_t>(li.legal)))));
        }
        LowStep step = env.step(t, low, static_cast<Action>(a));
        if (costed) {  // minus the true seconds; a failed insertion leaves the part as it was
          step.reward = -env.seconds(static_cast<Action>(a));
          if (fails != 0 && step.applied && a == static_cast<std::uint8_t>(Action::Assemble) && c_.rng.chance(fails)) {
            step.low = low;
            step.applied = false;
            step.finished = false;
          }
        }
        if (plans) {
          obs.seconds[a] -= step.reward;
          ++obs.count[a];
        }
        double reward = step.reward;
        if (fb && !(right_part && a == li.next)) {
          reward -= c_.hyper.feedback;
          if (!fbws) ++st.interactions;
        }
        if (pbrs) reward += w * (gamma * c_.potential.phi_low(t, step.low) - c_.potential.phi_low(t, low));
        const double v_next = step.finished ? 0.0
                              : !fb      ? best_v_[cache + step.low]
                                         : low_value(rows + std::size_t{step.low} * kRow, info[step.low].legal);
        if (!plans) update_low(row, counts, a, reward + gamma * v_next, cache + low);
        ++st.steps;
        ++n_steps;
        st.ret += step.reward;
        low = step.low;
        if (step.finished) {
          finished = true;
          break;
        }
        st.violations += (s.violated > 0 || c_.low_violated(t, low)) ? 1U : 0U;
      }
      if (!finished) break;  // step cap
      const TopState next = c_.finish(s, t);
      st.violations += next.violated > 0 ? 1U : 0U;
      const double g_n = c_.gamma_pow[std::min<std::size_t>(n_steps, c_.gamma_pow.size() - 1)];
      const std::uint32_t next_slot = next.finished == env.all() ? kNoSlot : top_slot(next);
      double v_next = 0.0;  // V(root, next) = max over next's unfinished parts
      if (next_slot != kNoSlot) {
        q_best = top_decisions(top_.values(next_slot), next_slot, next, q.data());
        v_next = q[q_best];
      }
      double shaping = 0.0;
      if (pbrs) shaping = g_n * next.phi() - s.phi();
      if (improved) shaping = (g_n * next.phi() - s.phi()) - c_.lookahead(s, t);
      if (!plans) update(top_.values(slot)[t], top_.counts(slot)[t], shaping + setup + g_n * v_next);
      while (ref_k < c_.reference.size() && next.finished.contains(c_.reference[ref_k])) ++ref_k;
      s = next;
      slot = next_slot;
    }
    st.complete = s.finished == env.all();
    if (plans) replan_if_measured();
    return st;
  }

  // ---- greedy rollout -------------------------------------------------------------------
  template <class Sink>
  PlanSummary rollout(Sink&& sink) const {
    PlanSummary p;
    const Environment& env = c_.env;
    const std::uint32_t cap = env.step_cap();
    const bool action_advice = c_.improved() && c_.potential.has_action_constraints();
    std::uint64_t sig = 0xcbf29ce484222325ULL;
    std::array<double, kMaxParts> scratch;
    TopState s;
    bool stuck = false;
    bool low_bad = false;  // an action-level constraint was violated
    while (s.finished != env.all() && p.steps < cap && !stuck) {
      const std::uint32_t slot = top_.find(c_.key(s));
      const PartIndex t = root_greedy(s, slot, scratch);
      if constexpr (requires { sink.state(s, t); }) sink.state(s, t);
      sink.part(t);
      if (c_.costed) p.seconds += env.truth().setup(s.context, t);
      std::uint8_t low = kLowDefault;
      bool finished = false;
      while (p.steps < cap) {
        const LowInfo& li = env.low(t, low);
        const double* row = low_row(slot, t, low);
        const auto a = !c_.feedback() && !action_advice
                           ? best_a_[std::size_t{c_.part_class[t]} * kLowStates + low]
                           : static_cast<std::uint8_t>(argmax_ordered(static_cast<std::uint64_t>(li.legal), [&](std::size_t i) {
                               return low_decision(row, t, low, i);
                             }));
        sink.action(t, static_cast<Action>(a));
        sig = (sig ^ (std::uint64_t{t} << 8 | a)) * 0x100000001b3ULL;
        const LowStep step = env.step(t, low, static_cast<Action>(a));
        if (c_.costed) {  // expected seconds: an insertion that fails with p is tried 1 / (1 - p) times
          const double d = env.seconds(static_cast<Action>(a));
          p.seconds += step.applied && a == static_cast<std::uint8_t>(Action::Assemble) ? d / (1.0 - env.truth().failure(t)) : d;
        }
        ++p.steps;
        low = step.low;
        if (step.finished) {
          finished = true;
          break;
        }
        const bool low_violating = c_.low_violated(t, low);
        const bool violating = s.violated > 0 || low_violating;
        p.violations += violating ? 1U : 0U;
        low_bad = low_bad || low_violating;
        if (!step.applied) {  // no learning: the same choice forever, until the cap
          if (violating) p.violations += cap - p.steps;
          p.steps = cap;
          stuck = true;
          break;
        }
      }
      if (!finished) break;
      s = c_.finish(s, t);
      p.violations += s.violated > 0 ? 1U : 0U;
    }
    p.complete = s.finished == env.all();
    p.shortest = p.complete && p.steps == env.shortest_episode();
    p.penalty = s.violated_weight;
    p.tradeoff_only = c_.costed && c_.hyper.sticky_violations && p.complete && p.violations > 0 && !low_bad &&
                      s.violated_weight < c_.hard_floor;
    p.signature = sig;
    return p;
  }

  /// The root's greedy choice in s (slot: s's row, or kNoSlot): argmax_ordered of
  /// top_decision over the unfinished parts, as the rollout chooses.
  PartIndex root_greedy(const TopState& s, std::uint32_t slot, std::array<double, kMaxParts>& scratch) const {
    const double* c_row = slot == kNoSlot ? (top_.initial(s.finished, scratch.data()), scratch.data()) : top_.values(slot);
    const PartSet avail = c_.env.all() - s.finished;
    return static_cast<PartIndex>(argmax_ordered(avail, [&](std::size_t i) {
      return top_decision(c_row, slot, s, static_cast<PartIndex>(i));
    }));
  }

  /// Whether a rollout now would make the same choices as the last one after_episode() made:
  /// every low-level greedy action as it was (the cache's, where the rollout uses it) and the
  /// root's greedy choice the same in each state the last plan passed through. Then its
  /// summary is the same too: it depends on the choices only. An exact test, cheaper than the
  /// rollout (no primitive steps); where the rollout does not use the cache, it says no.
  bool greedy_path_unchanged() const {
    if (!path_known_ || low_greedy_changed_) return false;
    std::array<double, kMaxParts> scratch;
    for (const auto& [s, t] : path_)
      if (root_greedy(s, top_.find(c_.key(s)), scratch) != t) return false;
    return true;
  }

  void after_episode() {
    ++c_.episodes;
    if (c_.dirty && c_.have_signature && greedy_path_unchanged()) {
      c_.dirty = false;  // the plan, and so its summary, is the last one
      if (c_.last_valid) ++c_.stable;
      else c_.stable = 0;
    } else if (c_.dirty || !c_.have_signature) {
      // The plan again; where the low level's greedy actions come from the cache, its path is
      // kept for greedy_path_unchanged().
      struct Recorder {
        std::vector<std::pair<TopState, PartIndex>>* path;
        void state(const TopState& s, PartIndex t) { path->emplace_back(s, t); }
        void part(PartIndex) {}
        void action(PartIndex, Action) {}
      } record{&path_};
      path_.clear();
      low_greedy_changed_ = false;
      path_known_ = !c_.feedback() && !(c_.improved() && c_.potential.has_action_constraints());
      const PlanSummary p = rollout(record);
      if (p.valid() && c_.have_signature && c_.last_valid && p.signature == c_.last_signature)
        ++c_.stable;
      else
        c_.stable = p.valid() ? 1 : 0;
      c_.last_signature = p.signature;
      c_.last_summary = p;
      c_.last_valid = p.valid();
      c_.have_signature = true;
      c_.dirty = false;
    } else if (c_.last_valid) {
      ++c_.stable;
    }
  }

 private:
  Common c_;
  Table top_;
  LowTable low_;
  // Greedy cache of context 0, per row (class x low state): argmax_ordered of the legal
  // actions' Q and its value (best_v_[class * kLowStates] is V(Manipulate, initial)).
  std::vector<double> best_v_;
  std::vector<std::uint8_t> best_a_;
  std::vector<std::uint8_t> legal_;
  // The last after_episode() rollout's root states and choices, and whether a greedy action
  // of the cache changed since (greedy_path_unchanged()).
  std::vector<std::pair<TopState, PartIndex>> path_;
  bool path_known_ = false;
  bool low_greedy_changed_ = true;
};

// Compiled once, in agent.cpp.
extern template class Agent<DenseTopTable>;
extern template class Agent<HashedTopTable>;

using AnyAgent = std::variant<Agent<DenseTopTable>, Agent<HashedTopTable>>;

}  // namespace heed::learn
