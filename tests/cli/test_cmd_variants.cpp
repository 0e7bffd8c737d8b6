#include "cli_run.hpp"
#include "variants/registry.hpp"

namespace {

using dpcheck::cli::testing::run;
namespace dv = dpcheck::variants;

TEST(VariantsCommand, ListsEveryRegistryEntryOnItsOwnLine) {
  const auto r = run({"variants"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty());
  std::vector<std::string> lines;
  std::istringstream s(r.out);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  const auto entries = dv::registry().entries();
  ASSERT_EQ(lines.size(), entries.size() + 1);  // plus the header line
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string& line = lines[i + 1];
    EXPECT_EQ(line.rfind(std::string(entries[i].name), 0), 0u) << line;
    EXPECT_NE(line.find(" " + std::string(dv::to_string(entries[i].kind())) + " "),
              std::string::npos)
        << line;
    EXPECT_NE(line.find(std::string(entries[i].summary)), std::string::npos) << line;
  }
}

TEST(VariantsCommand, JsonListsNameKindAndSummary) {
  const auto r = run({"variants", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto entries = dv::registry().entries();
  ASSERT_EQ(j.size(), entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    EXPECT_EQ(j[i]["name"], entries[i].name);
    EXPECT_EQ(j[i]["los_quantity"], dv::to_string(entries[i].kind()));
    EXPECT_EQ(j[i]["summary"], entries[i].summary);
  }
}

}  // namespace
