#include "codec.hpp"

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include <bit>
#include <type_traits>

namespace heed::store::codec {

namespace {

using nlohmann::json;

json set_json(const Assembly& a, const PartSet& s) {
  json j = json::array();
  s.for_each([&](std::size_t i) { j.push_back(a.parts[i].id); });
  return j;
}

struct Bad {
  std::string message;
};

PartIndex part_of(const Assembly& a, const json& j) {
  if (!j.is_string()) throw Bad{"a part is not given by its id"};
  auto p = a.find(j.get<std::string>());
  if (!p) throw Bad{fmt::format("part '{}' is not in the stored assembly", j.get<std::string>())};
  return *p;
}

PartSet set_of(const Assembly& a, const json& j) {
  if (!j.is_array()) throw Bad{"a set of parts is not a list"};
  PartSet s;
  for (const auto& e : j) s.insert(part_of(a, e));
  return s;
}

Action action_of(const json& j) {
  if (!j.is_string()) throw Bad{"an action is not a name"};
  auto act = parse_action(j.get<std::string>());
  if (!act) throw Bad{fmt::format("unknown action '{}'", j.get<std::string>())};
  return *act;
}

template <class F>
auto guarded(const std::string& text, F f) -> Expected<decltype(f(json()))> {
  try {
    return f(json::parse(text));
  } catch (const Bad& b) {
    return Diagnostic{"", 0, 0, b.message};
  } catch (const json::exception& e) {
    return Diagnostic{"", 0, 0, fmt::format("malformed JSON ({})", e.what())};
  }
}

template <class T>
std::string encode_le(const std::vector<T>& v) {
  static_assert(std::is_unsigned_v<T>);
  std::string out(v.size() * sizeof(T), '\0');
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t b = 0; b < sizeof(T); ++b)
      out[i * sizeof(T) + b] = static_cast<char>((static_cast<std::uint64_t>(v[i]) >> (8 * b)) & 0xff);
  return out;
}

template <class T>
bool decode_le(const std::string& bytes, std::vector<T>& out) {
  if (bytes.size() % sizeof(T) != 0) return false;
  out.assign(bytes.size() / sizeof(T), 0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::uint64_t x = 0;
    for (std::size_t b = 0; b < sizeof(T); ++b)
      x |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[i * sizeof(T) + b])) << (8 * b);
    out[i] = static_cast<T>(x);
  }
  return true;
}

}  // namespace

json predicates_json(const Assembly& a, const std::vector<Predicate>& ps,
                    const std::vector<std::pair<PartIndex, PartIndex>>& free) {
  json out = json::array();
  for (const auto& pred : ps) {
    out.push_back(std::visit(
        [&](const auto& p) -> json {
          using T = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<T, Before>) return {{"kind", "before"}, {"a", a.parts[p.a].id}, {"b", a.parts[p.b].id}};
          else if constexpr (std::is_same_v<T, First>) return {{"kind", "first"}, {"x", a.parts[p.x].id}};
          else if constexpr (std::is_same_v<T, Last>) return {{"kind", "last"}, {"x", a.parts[p.x].id}};
          else if constexpr (std::is_same_v<T, SetBefore>)
            return {{"kind", "set_before"}, {"earlier", set_json(a, p.earlier)}, {"later", set_json(a, p.later)}};
          else
            return {{"kind", "action_before"}, {"parts", set_json(a, p.parts)}, {"p", std::string(to_string(p.p))},
                    {"q", std::string(to_string(p.q))}};
        },
        pred));
  }
  for (auto [x, y] : free) out.push_back({{"kind", "free"}, {"a", a.parts[x].id}, {"b", a.parts[y].id}});
  return out;
}

json constraints_json(const Assembly& a, const std::vector<Constraint>& cs) {
  json out = json::array();
  for (const auto& c : cs) {
    json j;
    if (c.level == Constraint::Level::Part) {
      j = {{"level", "part"}, {"before", a.parts[c.before].id}, {"after", a.parts[c.after].id}};
    } else {
      j = {{"level", "action"}, {"part", a.parts[c.part].id}, {"p", std::string(to_string(c.p))},
           {"q", std::string(to_string(c.q))}};
    }
    j["weight"] = c.weight;
    j["soft"] = c.soft;
    j["source"] = c.source;
    out.push_back(std::move(j));
  }
  return out;
}

json hyper_json(const learn::Hyperparameters& h) {
  return {{"omega", h.omega},   {"gamma", h.gamma},       {"epsilon", h.epsilon},
          {"weight", h.weight}, {"feedback", h.feedback}, {"step_cap", h.step_cap},
          {"sticky_violations", h.sticky_violations}, {"physics_known", h.physics_known}};
}

json progress_json(const learn::TrainingProgress& p) {
  std::string window;
  for (bool v : p.window) window += v ? '1' : '0';
  json j = {{"episodes_since_advice", p.episodes_since_advice},
            {"stable", p.stable},
            {"converged", p.converged},
            {"idle", p.idle},
            {"window", window},
            {"block", p.block},
            {"block_violations", p.block_violations},
            {"rate_history", p.rate_history},
            {"epsilon", p.epsilon},
            {"alpha", p.alpha}};
  j["adapted_after"] = p.adapted_after ? json(*p.adapted_after) : json(nullptr);
  return j;
}

std::string predicates_text(const Assembly& a, const std::vector<Predicate>& ps,
                            const std::vector<std::pair<PartIndex, PartIndex>>& free) {
  return predicates_json(a, ps, free).dump();
}
std::string constraints_text(const Assembly& a, const std::vector<Constraint>& cs) {
  return constraints_json(a, cs).dump();
}
std::string hyper_text(const learn::Hyperparameters& h) { return hyper_json(h).dump(); }
std::string progress_text(const learn::TrainingProgress& p) { return progress_json(p).dump(); }

Expected<std::vector<Predicate>> parse_predicates(const Assembly& a, const std::string& text,
                                                  std::vector<std::pair<PartIndex, PartIndex>>* free) {
  return guarded(text, [&](const json& j) {
    if (!j.is_array()) throw Bad{"the predicates are not a list"};
    std::vector<Predicate> out;
    for (const auto& p : j) {
      const std::string kind = p.at("kind").get<std::string>();
      if (kind == "before") out.emplace_back(Before{part_of(a, p.at("a")), part_of(a, p.at("b"))});
      else if (kind == "first") out.emplace_back(First{part_of(a, p.at("x"))});
      else if (kind == "last") out.emplace_back(Last{part_of(a, p.at("x"))});
      else if (kind == "set_before") out.emplace_back(SetBefore{set_of(a, p.at("earlier")), set_of(a, p.at("later"))});
      else if (kind == "action_before")
        out.emplace_back(ActionBefore{set_of(a, p.at("parts")), action_of(p.at("p")), action_of(p.at("q"))});
      else if (kind == "free" && free != nullptr) free->emplace_back(part_of(a, p.at("a")), part_of(a, p.at("b")));
      else throw Bad{fmt::format("unknown predicate '{}'", kind)};
    }
    return out;
  });
}

Expected<std::vector<Constraint>> parse_constraints(const Assembly& a, const std::string& text) {
  return guarded(text, [&](const json& j) {
    if (!j.is_array()) throw Bad{"the constraints are not a list"};
    std::vector<Constraint> out;
    for (const auto& e : j) {
      Constraint c;
      const std::string level = e.at("level").get<std::string>();
      if (level == "part") {
        c.level = Constraint::Level::Part;
        c.before = part_of(a, e.at("before"));
        c.after = part_of(a, e.at("after"));
      } else if (level == "action") {
        c.level = Constraint::Level::Action;
        c.part = part_of(a, e.at("part"));
        c.p = action_of(e.at("p"));
        c.q = action_of(e.at("q"));
      } else {
        throw Bad{fmt::format("unknown constraint level '{}'", level)};
      }
      c.weight = e.at("weight").get<double>();
      c.soft = e.at("soft").get<bool>();
      c.source = e.at("source").get<AdviceId>();
      if (!(c.weight > 0)) throw Bad{"a constraint weight is not positive"};
      out.push_back(c);
    }
    return out;
  });
}

Expected<learn::Hyperparameters> parse_hyper(const std::string& text) {
  return guarded(text, [&](const json& j) {
    learn::Hyperparameters h;
    h.omega = j.at("omega").get<double>();
    h.gamma = j.at("gamma").get<double>();
    h.epsilon = j.at("epsilon").get<double>();
    h.weight = j.at("weight").get<double>();
    h.feedback = j.at("feedback").get<double>();
    h.step_cap = j.at("step_cap").get<std::uint32_t>();
    h.sticky_violations = j.at("sticky_violations").get<bool>();
    // Sessions stored before --physics existed were trained the paper's way: the physics
    // told, as they go on (docs/persistence.md).
    h.physics_known = j.contains("physics_known") ? j.at("physics_known").get<bool>() : false;
    if (auto d = learn::validate(h)) throw Bad{d->message};
    return h;
  });
}

Expected<learn::TrainingProgress> parse_progress(const std::string& text) {
  return guarded(text, [&](const json& j) {
    learn::TrainingProgress p;
    p.episodes_since_advice = j.at("episodes_since_advice").get<std::uint64_t>();
    p.stable = j.at("stable").get<std::uint64_t>();
    p.converged = j.at("converged").get<bool>();
    p.idle = j.at("idle").get<bool>();
    for (char c : j.at("window").get<std::string>()) {
      if (c != '0' && c != '1') throw Bad{"the violation window is not a string of 0 and 1"};
      p.window.push_back(c == '1');
    }
    p.block = j.at("block").get<std::uint64_t>();
    p.block_violations = j.at("block_violations").get<std::uint64_t>();
    if (p.block_violations > p.block) throw Bad{"more violations in a block than episodes"};
    p.rate_history = j.at("rate_history").get<std::vector<double>>();
    p.epsilon = j.at("epsilon").get<double>();
    p.alpha = j.at("alpha").get<double>();
    if (const auto& a = j.at("adapted_after"); !a.is_null()) p.adapted_after = a.get<std::uint64_t>();
    return p;
  });
}

std::string encode(const std::vector<std::uint64_t>& v) { return encode_le(v); }
std::string encode(const std::vector<std::uint32_t>& v) { return encode_le(v); }
std::string encode(const std::vector<std::uint16_t>& v) { return encode_le(v); }
std::string encode(const std::vector<double>& v) {
  std::vector<std::uint64_t> bits(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) bits[i] = std::bit_cast<std::uint64_t>(v[i]);
  return encode_le(bits);
}
bool decode(const std::string& bytes, std::vector<std::uint64_t>& out) { return decode_le(bytes, out); }
bool decode(const std::string& bytes, std::vector<std::uint32_t>& out) { return decode_le(bytes, out); }
bool decode(const std::string& bytes, std::vector<std::uint16_t>& out) { return decode_le(bytes, out); }
bool decode(const std::string& bytes, std::vector<double>& out) {
  std::vector<std::uint64_t> bits;
  if (!decode_le(bytes, bits)) return false;
  out.resize(bits.size());
  for (std::size_t i = 0; i < bits.size(); ++i) out[i] = std::bit_cast<double>(bits[i]);
  return true;
}

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex64(std::uint64_t v) { return fmt::format("{:016x}", v); }

}  // namespace heed::store::codec
