#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "cli/command.hpp"
#include "cli/input_validation.hpp"
#include "cli/json_certified.hpp"

namespace {

namespace cli = dpcheck::cli;

cli::DecimalValue dec(const char* s) { return cli::DecimalValue::from_validated(s); }

TEST(DecimalValue, EqualValuesInEverySpellingCompareEqual) {
  EXPECT_EQ(dec("0.5"), dec("5e-1"));
  EXPECT_EQ(dec("0.5"), dec("0.50000"));
  EXPECT_EQ(dec("0.5"), dec("500E-3"));
  EXPECT_EQ(dec("0.5"), dec("+.5"));
  EXPECT_EQ(dec("5."), dec("5"));
  EXPECT_EQ(dec("-0"), dec("0.000e7"));
  EXPECT_EQ(dec("180"), dec("1.8e2"));
}

TEST(DecimalValue, OrdersExactlyWhereADoubleCannot) {
  // Both neighbours of 0.5 round to 0.5 in double; the exact order must survive.
  EXPECT_LT(dec("0.49999999999999999999999999999"), dec("0.5"));
  EXPECT_GT(dec("0.50000000000000000000000000001"), dec("0.5"));
  EXPECT_LT(dec("-0.50000000000000000000000000001"), dec("-0.5"));
  EXPECT_GT(dec("-0.49999999999999999999999999999"), dec("-0.5"));
  EXPECT_LT(dec("-1e-300"), dec("0"));
  EXPECT_GT(dec("1e-300"), dec("0"));
  EXPECT_LT(dec("9.99e99"), dec("1e100"));
  EXPECT_LT(dec("0.0999"), dec("0.1"));
  EXPECT_LT(dec("0.1"), dec("0.10001"));
  EXPECT_GT(dec("10"), dec("9.999999999999999999999"));
}

TEST(DecimalValue, MultipliesExactly) {
  EXPECT_EQ(dec("56.25") * dec("3.2"), dec("180"));
  EXPECT_LT(dec("56.2499999999999999999999999") * dec("3.2"), dec("180"));
  EXPECT_EQ(dec("-2.5") * dec("0.4"), dec("-1"));
  EXPECT_EQ(dec("0") * dec("7"), dec("0"));
  EXPECT_EQ((dec("56.25") * dec("3.2")).to_string(), "180");
  EXPECT_EQ(dec("-0.0025").to_string(), "-0.0025");
  EXPECT_EQ(dec("1.5e40").to_string(), "1.5e40");
}

TEST(InputValidation, RejectionIsOneLineNamingFlagValueAndRange) {
  try {
    cli::parse_delta("--delta", "0.7");
    FAIL() << "0.7 accepted";
  } catch (const cli::UsageError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--delta"), std::string::npos);
    EXPECT_NE(m.find("'0.7'"), std::string::npos);
    EXPECT_NE(m.find(cli::kDeltaAccepted), std::string::npos);
  }
  // One escaping for every error line (text::printable_text): control bytes and bytes that
  // are not UTF-8 as \xHH; well-formed UTF-8 kept.
  EXPECT_EQ(cli::printable("a\nb"), "a\\x0Ab");
  EXPECT_EQ(cli::printable("δ\xFF"), "δ\\xFF");
  EXPECT_EQ(cli::printable(std::string(100, 'x')), std::string(80, 'x') + "...");
}

TEST(InputValidation, DigitsAcceptTheDocumentedRange) {
  EXPECT_EQ(cli::parse_digits("--digits", "10"), 10);
  EXPECT_EQ(cli::parse_digits("--digits", "+030"), 30);
  EXPECT_EQ(cli::parse_digits("--digits", "200"), 200);
  EXPECT_THROW(cli::parse_digits("--digits", "0200000"), cli::UsageError);
  EXPECT_THROW(cli::parse_digits("--digits", ""), cli::UsageError);
}

TEST(InputValidation, VectorsMayBeAnyLengthButNotZero) {
  const auto v = cli::parse_vector("--u", " 2, -3.5e2 ,0");
  EXPECT_EQ(v[0].text, "2");
  EXPECT_EQ(v[1].text, "-3.5e2");
  EXPECT_NO_THROW(cli::parse_vector("--u", "1e15,-1e15,1e-200"));
  EXPECT_NO_THROW(cli::parse_vector("--u", "0,0,1e-15"));
  EXPECT_THROW(cli::parse_vector("--u", "0,0,0.0"), cli::UsageError);
  EXPECT_THROW(cli::parse_vector("--u", "0,0,9.9e-16"), cli::UsageError);
  EXPECT_THROW(cli::parse_vector("--u", "0,0,1.0000000000000000000001e15"), cli::UsageError);
}

TEST(JsonNumbers, DoublesRoundTripBitForBit) {
  // The JSON "value" promise: the printed number parses back to the identical double.
  std::mt19937_64 gen(20240601);
  std::vector<double> xs = {0.1,
                            1.0 / 3,
                            2.66666026668495232e-9,
                            0.9999973782443063,
                            std::numeric_limits<double>::min(),
                            std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::max(),
                            std::nextafter(1.0, 2.0),
                            std::nextafter(1.0, 0.0),
                            -0.0};
  for (int i = 0; i < 20000; ++i) {
    const double x = std::bit_cast<double>(gen());
    if (std::isfinite(x)) xs.push_back(x);
  }
  for (double x : xs) {
    const cli::Json j = x;
    const double back = nlohmann::json::parse(j.dump()).get<double>();
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(x)) << j.dump();
  }
}

TEST(JsonNumbers, InputShapeCarriesTheTextAndNearestDouble) {
  const cli::Number n = cli::parse_delta("--delta", "0.00200000000000000000000000000001");
  const cli::Json j = cli::input_json(n, 42);
  EXPECT_EQ(j["decimal"], "0.00200000000000000000000000000001");
  EXPECT_EQ(j["value"].get<double>(), 0.002);
  EXPECT_EQ(j["certified_digits"], 42);
}

}  // namespace

namespace {

std::string rejection(const char* text) {
  try {
    cli::parse_tol12("--tol12", text);
  } catch (const cli::UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(InputValidation, HexWordsStandForTheirExactDecimal) {
  // TOL12 of STS-1 as the AP-101 holds it, and its long-format extension.
  EXPECT_EQ(cli::parse_tol12("--tol12", "X'40FFFFD4'").value, dec("0.9999973773956298828125"));
  EXPECT_EQ(cli::parse_tol12("--tol12", "x'40ffffd400000000'").value,
            dec("0.9999973773956298828125"));
  EXPECT_EQ(cli::parse_component("--u", "X'C1100000'").value, dec("-1"));
  EXPECT_EQ(cli::parse_component("--u", "X'40199999'").value, dec("0.0999999642372131347656250"));
}

TEST(InputValidation, MalformedHexWordsAreRejectedNamingTheWord) {
  for (const char* bad : {"X'4110000'", "X'41100000", "X'4110000G'", "X'40012345'", "X''"}) {
    const std::string m = rejection(bad);
    EXPECT_NE(m.find(std::string("'") + bad + "'"), std::string::npos) << bad << ": " << m;
    EXPECT_NE(m.find("accepted:"), std::string::npos) << m;
  }
  // A hex word is still range-checked: 1.0 is not a TOL12.
  EXPECT_NE(rejection("X'41100000'").find("not strictly between -1 and 1"), std::string::npos);
}
