// How the store writes heed values (store/codec.hpp): exact bytes and JSON on tiny cases,
// and the inverses.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "heed/assembly.hpp"
#include "store/codec.hpp"

namespace heed::store::codec {
namespace {

using namespace std::string_literals;

TEST(Codec, BlobsAreLittleEndian) {
  EXPECT_EQ(encode(std::vector<std::uint32_t>{1, 0x01020304}), "\x01\0\0\0\x04\x03\x02\x01"s);
  EXPECT_EQ(encode(std::vector<std::uint16_t>{0xabcd}), "\xcd\xab"s);
  EXPECT_EQ(encode(std::vector<std::uint64_t>{0x0102030405060708ULL}), "\x08\x07\x06\x05\x04\x03\x02\x01"s);
  EXPECT_EQ(encode(std::vector<double>{1.0}), "\0\0\0\0\0\0\xf0\x3f"s);  // 0x3ff0000000000000
  EXPECT_EQ(encode(std::vector<double>{}), "");
}

TEST(Codec, DecodeIsTheInverseAndRefusesPartialEntries) {
  std::vector<std::uint32_t> u32;
  ASSERT_TRUE(decode("\x01\0\0\0\x04\x03\x02\x01"s, u32));
  EXPECT_EQ(u32, (std::vector<std::uint32_t>{1, 0x01020304}));
  std::vector<double> d;
  ASSERT_TRUE(decode(encode(std::vector<double>{-0.5, 1e300}), d));
  EXPECT_EQ(d, (std::vector<double>{-0.5, 1e300}));
  EXPECT_FALSE(decode("\x01\x02\x03"s, u32));
  std::vector<std::uint16_t> u16;
  EXPECT_FALSE(decode("\x01"s, u16));
  std::vector<std::uint64_t> u64;
  EXPECT_FALSE(decode(std::string(9, '\0'), u64));
}

TEST(Codec, Fnv1aAndHex) {
  EXPECT_EQ(fnv1a(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a("a", fnv1a("")), fnv1a("a"));  // chained
  EXPECT_EQ(hex64(0xab), "00000000000000ab");
  EXPECT_EQ(hex64(~std::uint64_t{0}), "ffffffffffffffff");
}

class CodecJson : public ::testing::Test {
 protected:
  Assembly a = *load_assembly("cranfield");
  PartIndex id(const char* s) const { return *a.find(s); }
};

TEST_F(CodecJson, ConstraintsNamePartsById) {
  Constraint part;
  part.before = id("plate1");
  part.after = id("shaft");
  part.source = 3;
  Constraint action;
  action.level = Constraint::Level::Action;
  action.part = id("lever");
  action.p = Action::Position;
  action.q = Action::Assemble;
  action.weight = 0.5;
  action.soft = true;
  action.source = 4;
  const auto j = constraints_json(a, {part, action});
  EXPECT_EQ(j.dump(),
            R"([{"after":"shaft","before":"plate1","level":"part","soft":false,"source":3,"weight":1.0},)"
            R"({"level":"action","p":"position","part":"lever","q":"assemble","soft":true,"source":4,"weight":0.5}])");
  auto back = parse_constraints(a, j.dump());
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(*back, (std::vector<Constraint>{part, action}));
}

TEST_F(CodecJson, PredicatesRoundTrip) {
  const std::vector<Predicate> ps{First{id("plate1")}, Before{id("shaft"), id("lever")}};
  const auto j = predicates_json(a, ps);
  EXPECT_EQ(j.dump(), R"([{"kind":"first","x":"plate1"},{"a":"shaft","b":"lever","kind":"before"}])");
  auto back = parse_predicates(a, j.dump());
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->size(), 2U);
  EXPECT_EQ(std::get<First>((*back)[0]).x, id("plate1"));
  EXPECT_EQ(std::get<Before>((*back)[1]).b, id("lever"));
}

TEST_F(CodecJson, WhatIsWrongIsSaid) {
  EXPECT_EQ(parse_predicates(a, "{}").error().message, "the predicates are not a list");
  EXPECT_EQ(parse_predicates(a, R"([{"kind":"first","x":"nosuch"}])").error().message,
            "part 'nosuch' is not in the stored assembly");
  EXPECT_EQ(parse_predicates(a, R"([{"kind":"sideways"}])").error().message, "unknown predicate 'sideways'");
  EXPECT_EQ(parse_constraints(a, R"([{"level":"part","before":"plate1","after":"shaft","weight":0,"soft":false,"source":1}])")
                .error()
                .message,
            "a constraint weight is not positive");
  EXPECT_EQ(parse_constraints(a, "not json").error().message.rfind("malformed JSON (", 0), 0U);
}

TEST(Codec, HyperparametersRoundTrip) {
  learn::Hyperparameters h;
  h.omega = 0.75;
  h.step_cap = 99;
  auto back = parse_hyper(hyper_json(h).dump());
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->omega, 0.75);
  EXPECT_EQ(back->step_cap, 99U);
  EXPECT_EQ(back->gamma, h.gamma);
  EXPECT_EQ(back->sticky_violations, h.sticky_violations);
}

}  // namespace
}  // namespace heed::store::codec
