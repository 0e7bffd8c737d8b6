// An Outcome survives the trip through text that a --jobs worker or a --shard record makes.
#include <gtest/gtest.h>

#include "properties/driver.hpp"
#include "properties/outcome_codec.hpp"
#include "properties/property.hpp"
#include "variants/registry.hpp"

namespace dp = dpcheck::properties;

namespace {

const dp::PropertyDef& def(const std::string& id) {
  for (const auto& d : dp::catalogue())
    if (d.id == id) return d;
  throw std::runtime_error("no property " + id);
}

void expect_round_trip(const dp::Outcome& o) {
  const std::string text = dp::encode(o);
  const dp::Outcome back = dp::decode_outcome(text);
  EXPECT_EQ(dp::encode(back), text);
  EXPECT_EQ(back.property_id, o.property_id);
  EXPECT_EQ(back.scalar, o.scalar);
  EXPECT_EQ(back.status, o.status);
  EXPECT_EQ(back.expectation, o.expectation);
  EXPECT_EQ(back.seed, o.seed);
  EXPECT_EQ(back.distribution, o.distribution);
  ASSERT_EQ(back.counterexample.has_value(), o.counterexample.has_value());
  if (o.counterexample) {
    EXPECT_EQ(back.counterexample->fields, o.counterexample->fields);
    EXPECT_EQ(back.counterexample->replay, o.counterexample->replay);
    EXPECT_EQ(back.counterexample->reproduce, o.counterexample->reproduce);
  }
}

}  // namespace

TEST(OutcomeCodec, APropertyRunWithACounterexampleRoundTrips) {
  // approx_dp's cosine above 1 is the memo's anomaly: a shrunk counterexample, tags, hex.
  const auto* e = dpcheck::variants::registry().find("approx_dp");
  ASSERT_NE(e, nullptr);
  for (dp::Scalar s : {dp::Scalar::f32, dp::Scalar::f64}) {
    const dp::Outcome o = dp::run_property(def("P-COS-LE-1"), *e, s, dp::RunSettings{1, 200});
    ASSERT_TRUE(o.counterexample.has_value()) << dp::name(s);
    expect_round_trip(o);
  }
}

TEST(OutcomeCodec, APassingRunAndEveryStatusRoundTrip) {
  dp::Outcome o;
  o.property_id = "P-X";
  o.variant = "v \"quoted\"\n";
  o.seed = 18446744073709551615ull;
  o.distribution = {{"a,b", 3}, {"untagged", 1}};
  o.outside_example = std::string("nul\0byte", 8);
  for (auto st :
       {dp::Outcome::Status::passed, dp::Outcome::Status::failed, dp::Outcome::Status::gave_up,
        dp::Outcome::Status::error, dp::Outcome::Status::not_resolvable}) {
    o.status = st;
    expect_round_trip(o);
  }
}

TEST(OutcomeCodec, TextThatIsNotAnOutcomeIsRejected) {
  for (const char* bad : {"", "{}", "[1]", "{\"property_id\":1}"})
    EXPECT_THROW(dp::decode_outcome(bad), std::invalid_argument) << bad;
  std::string text = dp::encode(dp::Outcome{});
  text.replace(text.find("\"double\""), 8, "\"quad\"");
  EXPECT_THROW(dp::decode_outcome(text), std::invalid_argument);
}
