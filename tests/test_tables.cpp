// The learner's fitness tables (learn/tables.hpp): neutral initial values, the dense and the
// hashed top-level table behind one concept, and Manipulate's low-level rows.
#include <gtest/gtest.h>

#include <vector>

#include "learn/tables.hpp"

namespace heed::learn {
namespace {

PartSet set_of(std::initializer_list<std::size_t> parts) {
  PartSet s;
  for (auto p : parts) s.insert(p);
  return s;
}

// Three parts whose shortest episodes return -1, -2 and -3.
const NeutralInit kInit(std::vector<double>{-1.0, -2.0, -3.0});

std::vector<double> initial(const PartSet& finished) {
  std::vector<double> v(3);
  kInit(finished, v.data());
  return v;
}

TEST(Tables, NeutralValuesAreTheReturnOfFinishingTheOthers) {
  EXPECT_EQ(initial({}), (std::vector<double>{-5.0, -4.0, -3.0}));  // -6 minus the part itself
  EXPECT_EQ(initial(set_of({1})), (std::vector<double>{-3.0, 0.0, -1.0}));
  EXPECT_EQ(initial(set_of({0, 1, 2})), (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_EQ(kInit.parts(), 3U);
}

TEST(Tables, DenseTableHasOneSlotPerFinishedSet) {
  DenseTopTable t(kInit);
  EXPECT_EQ(t.size(), 8U);
  const TopKey k{set_of({0, 2}), 0};
  EXPECT_EQ(t.slot(k), 5U);
  EXPECT_EQ(t.find(k), 5U);
  EXPECT_EQ(t.key(6), (TopKey{set_of({1, 2}), 0}));
  const double* v = t.values(1);  // {0} finished
  EXPECT_EQ(std::vector<double>(v, v + 3), (std::vector<double>{0.0, -3.0, -2.0}));
  t.values(1)[1] = 7.5;
  t.counts(1)[1] = 4;
  t.reset_counts();
  EXPECT_EQ(t.counts(1)[1], 0U);
  EXPECT_EQ(t.values(1)[1], 7.5);  // values stay
  t.clear();
  EXPECT_EQ(t.values(1)[1], -3.0);
}

TEST(Tables, HashedTableInsertsInOrderAndFindsAfterGrowing) {
  HashedTopTable t(kInit);
  const TopKey a{set_of({1}), 0}, b{set_of({1}), 42};  // the record tells them apart
  EXPECT_EQ(t.find(a), kNoSlot);
  EXPECT_EQ(t.slot(a), 0U);
  EXPECT_EQ(t.slot(b), 1U);
  EXPECT_EQ(t.slot(a), 0U);  // found, not inserted again
  EXPECT_EQ(t.size(), 2U);
  EXPECT_EQ(t.key(1), b);
  const double* v = t.values(1);
  EXPECT_EQ(std::vector<double>(v, v + 3), (std::vector<double>{-3.0, 0.0, -1.0}));
  // Past half of the 1024-entry index it rehashes; every key keeps its slot.
  for (std::uint64_t r = 1; r <= 700; ++r) EXPECT_EQ(t.slot(TopKey{set_of({0}), r}), r + 1);
  EXPECT_EQ(t.size(), 702U);
  for (std::uint64_t r = 1; r <= 700; ++r) ASSERT_EQ(t.find(TopKey{set_of({0}), r}), r + 1);
  EXPECT_EQ(t.find(a), 0U);
  t.counts(0)[2] = 3;
  t.reset_counts();
  EXPECT_EQ(t.counts(0)[2], 0U);
  t.clear();
  EXPECT_EQ(t.size(), 0U);
  EXPECT_EQ(t.find(a), kNoSlot);
}

TEST(Tables, LowRowsAndContexts) {
  LowTable low(2, 6);  // two classes, six low states
  EXPECT_EQ(low.row(0, 0, 0), 0U);
  EXPECT_EQ(low.row(0, 1, 0), 30U);
  EXPECT_EQ(low.row(1, 1, 2), 100U);  // ((1 * 2 + 1) * 6 + 2) * 5
  std::vector<double> fresh(60);
  for (std::size_t i = 0; i < fresh.size(); ++i) fresh[i] = -static_cast<double>(i);
  low.ensure_contexts(2, fresh);
  EXPECT_EQ(low.contexts(), 2U);
  ASSERT_EQ(low.raw_values().size(), 120U);
  EXPECT_EQ(low.values(low.row(1, 0, 1))[3], -8.0);  // context 1 starts as `fresh`: entry 5 + 3
  EXPECT_EQ(low.raw_counts(), std::vector<std::uint32_t>(120, 0U));
  low.ensure_contexts(1, fresh);  // already there
  EXPECT_EQ(low.raw_values().size(), 120U);
  low.counts(7)[0] = 2;
  low.reset_counts();
  EXPECT_EQ(low.raw_counts()[7], 0U);
  low.clear();
  EXPECT_EQ(low.contexts(), 0U);
  EXPECT_TRUE(low.raw_values().empty());
}

}  // namespace
}  // namespace heed::learn
