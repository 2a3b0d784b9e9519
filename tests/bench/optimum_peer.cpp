// The dynamic programme's side of the MiniZinc check (docs/performance.md, "The exact
// optimum"): generated assemblies with costs (heed generate --costs), the DP's optimum and its
// time, and each instance as MiniZinc data in integer milliseconds for
// tests/bench/minizinc/sequence.mzn. One JSON line per instance on standard output.
//
//   optimum_peer PARTS SEED_FROM SEED_TO OUT_DIR [RELATIONS]
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "heed/costs.hpp"
#include "heed/generate.hpp"

namespace {

long ms(double seconds) { return std::lround(seconds * 1000.0); }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: optimum_peer PARTS SEED_FROM SEED_TO OUT_DIR [RELATIONS]\n");
    return 2;
  }
  const std::size_t parts = std::strtoul(argv[1], nullptr, 10);
  const std::uint64_t from = std::strtoull(argv[2], nullptr, 10), to = std::strtoull(argv[3], nullptr, 10);
  const std::string dir = argv[4];
  const double relations = argc > 5 ? std::strtod(argv[5], nullptr) : 1.0;
  for (std::uint64_t seed = from; seed <= to; ++seed) {
    heed::GenerateOptions g;
    g.parts = parts;
    g.kinds = std::max<std::size_t>(1, parts / 3);
    g.seed = seed;
    g.relations_per_part = relations;
    g.costs = true;
    auto a = heed::generate_assembly(g);
    if (!a) {
      std::fprintf(stderr, "%s\n", heed::format_as(a.error()).c_str());
      return 1;
    }
    const heed::CostModel model(*a);
    std::vector<heed::PartSet> before(a->size());
    for (auto [b, af] : a->physical) before[af].insert(b);
    // The median of five solves (the first one included).
    std::vector<double> times;
    heed::Optimum o;
    for (int k = 0; k < 5; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      o = heed::optimal_sequence(model, before, {});
      times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(times.begin(), times.end());
    // MiniZinc data: the same costs rounded to milliseconds.
    const std::string path = fmt::format("{}/n{}-s{}.dzn", dir, parts, seed);
    std::ofstream f(path);
    f << fmt::format("n = {};\nmanip = [", parts);
    for (std::size_t t = 0; t < parts; ++t) f << (t ? ", " : "") << ms(model.manipulation(static_cast<heed::PartIndex>(t)));
    f << "];\nstart = [";
    for (std::size_t t = 0; t < parts; ++t) f << (t ? ", " : "") << ms(model.setup(0, static_cast<heed::PartIndex>(t)));
    f << "];\nsetup = [|";
    for (std::size_t p = 0; p < parts; ++p) {
      for (std::size_t t = 0; t < parts; ++t)
        f << (t ? ", " : " ")
          << ms(model.setup(model.context_after(static_cast<heed::PartIndex>(p)), static_cast<heed::PartIndex>(t)));
      f << " |";
    }
    f << "];\n";
    f << fmt::format("m = {};\npre_before = [", a->physical.size());
    for (std::size_t k = 0; k < a->physical.size(); ++k) f << (k ? ", " : "") << a->physical[k].before + 1;
    f << "];\npre_after = [";
    for (std::size_t k = 0; k < a->physical.size(); ++k) f << (k ? ", " : "") << a->physical[k].after + 1;
    f << "];\n";
    f.close();
    // The DP's optimum in the same rounded milliseconds, for an exact comparison.
    long rounded = 0;
    if (o.exact()) {
      heed::PartIndex prev = 0;
      for (std::size_t k = 0; k < o.sequence.size(); ++k) {
        const heed::PartIndex t = o.sequence[k];
        rounded += ms(model.manipulation(t)) + (k == 0 ? ms(model.setup(0, t)) : ms(model.setup(model.context_after(prev), t)));
        prev = t;
      }
    }
    std::printf("{\"parts\": %zu, \"seed\": %llu, \"exact\": %s, \"seconds\": %.6f, \"rounded_ms\": %ld, \"states\": %zu, "
                "\"dp_seconds_median\": %.6g, \"dzn\": \"%s\"}\n",
                parts, static_cast<unsigned long long>(seed), o.exact() ? "true" : "false", o.seconds, rounded, o.states,
                times[2], path.c_str());
  }
  return 0;
}
