// The process pool and the shard split: results independent of the number of workers,
// failures reported rather than lost, and the --shard grammar.
#include <gtest/gtest.h>
#include <unistd.h>

#include <set>
#include <string>
#include <vector>

#include "distribute/process_pool.hpp"
#include "distribute/shard.hpp"

namespace dd = dpcheck::distribute;

namespace {

std::vector<std::size_t> first(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

// Uneven costs and sizes, including an empty result and one larger than a pipe's buffer,
// so that finishing order differs from index order.
std::string unit(std::size_t i) {
  if (i % 7 == 3) ::usleep(2000);
  if (i == 5) return "";
  if (i == 11) return std::string(200000, static_cast<char>('a' + i % 26));
  return "unit " + std::to_string(i * i) + std::string(i % 5, '\0');
}

}  // namespace

TEST(ProcessPool, ResultsAreInIndexOrderForEveryJobCount) {
  const auto idx = first(40);
  std::vector<std::string> expected;
  for (std::size_t i : idx) expected.push_back(unit(i));
  for (int jobs : {1, 2, 3, 8, 64}) {
    std::multiset<std::size_t> done;
    const auto got = dd::map_in_processes(idx, jobs, unit, [&](std::size_t i) { done.insert(i); });
    EXPECT_EQ(got, expected) << jobs << " jobs";
    EXPECT_EQ(done, std::multiset<std::size_t>(idx.begin(), idx.end())) << jobs << " jobs";
  }
}

TEST(ProcessPool, ASubsetOfIndicesIsComputedAndReturnedInItsOrder) {
  const std::vector<std::size_t> idx{9, 2, 30};
  const auto got = dd::map_in_processes(idx, 2, unit);
  EXPECT_EQ(got, (std::vector<std::string>{unit(9), unit(2), unit(30)}));
  EXPECT_TRUE(dd::map_in_processes({}, 2, unit).empty());
}

TEST(ProcessPool, AUnitThatThrowsFailsTheCallWithItsIndexAndText) {
  auto fn = [](std::size_t i) -> std::string {
    if (i == 13) throw std::runtime_error("thirteen");
    return std::to_string(i);
  };
  for (int jobs : {1, 2, 4}) {
    try {
      dd::map_in_processes(first(30), jobs, fn);
      ADD_FAILURE() << "no error with " << jobs << " jobs";
    } catch (const dd::UnitError& e) {
      EXPECT_STREQ(e.what(), "unit 13: thirteen") << jobs << " jobs";
    }
  }
}

TEST(ProcessPool, AWorkerThatDiesFailsTheCall) {
  auto fn = [](std::size_t i) -> std::string {
    if (i == 4) ::_exit(3);
    return std::to_string(i);
  };
  EXPECT_THROW(dd::map_in_processes(first(10), 2, fn), dd::UnitError);
}

TEST(ProcessPool, AvailableCoresIsPositive) { EXPECT_GE(dd::available_cores(), 1); }

TEST(Shard, ParsesIOfN) {
  const dd::Shard s = dd::parse_shard("2/7");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 7);
  EXPECT_EQ(s.text(), "2/7");
  EXPECT_TRUE(s.owns(2));
  EXPECT_TRUE(s.owns(9));
  EXPECT_FALSE(s.owns(3));
  EXPECT_EQ(dd::parse_shard("0/1").count, 1);
}

TEST(Shard, EveryUnitBelongsToExactlyOneShard) {
  for (int n : {1, 3, 7})
    for (std::size_t u = 0; u < 100; ++u) {
      int owners = 0;
      for (int i = 0; i < n; ++i) owners += dd::Shard{i, n}.owns(u) ? 1 : 0;
      EXPECT_EQ(owners, 1) << u << " of " << n;
    }
}

TEST(Shard, MalformedSpecificationsAreRejectedWithTheAcceptedForm) {
  for (const char* bad : {"", "3", "3/3", "4/3", "0/0", "-1/3", "a/b", "1/", "/2", "1/2/3", "1 /2",
                          "0/10001", "999999/1000000"}) {
    try {
      dd::parse_shard(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("'" + std::string(bad) + "'"), std::string::npos) << m;
      EXPECT_NE(m.find("accepted: I/N with 0 <= I < N"), std::string::npos) << m;
    }
  }
}
