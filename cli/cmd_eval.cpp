// dpcheck eval: end-point pairs through every registered variant beside the oracle truth.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <type_traits>

#include "cli/command.hpp"
#include "cli/json_certified.hpp"
#include "cli/shared_flags.hpp"
#include "cli/text_table.hpp"
#include "oracle/oracle.hpp"
#include "properties/scalar.hpp"
#include "variants/decimal.hpp"
#include "variants/registry.hpp"
#include "variants/thresholds.hpp"

namespace dpcheck::cli {
namespace {

/// "float, double, ... or hfp64": every scalar type's name, from properties::kAllScalars.
std::string scalar_accepted() {
  std::string out;
  const auto& all = properties::kAllScalars;
  for (std::size_t k = 0; k < all.size(); ++k)
    out += std::string(k == 0                ? ""
                       : k + 1 == all.size() ? " or "
                                             : ", ") +
           std::string(properties::name(all[k]));
  return out;
}
constexpr std::string_view kAddPolicyAccepted = "guard-digit or wide";
constexpr std::string_view kInputAccepted =
    "a readable CSV file (or - for stdin) of lines delta,ux,uy,uz,vx,vy,vz";
constexpr std::string_view kInputSizeAccepted =
    "an input of at most 1 GiB (1073741824 bytes); split a larger one";
/// Limits on --input (README, "The other commands"): one line is held at a time.
constexpr std::size_t kMaxInputLineBytes = 4096;
constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{1} << 30;
constexpr std::array<std::string_view, 7> kFields = {"delta", "ux", "uy", "uz", "vx", "vy", "vz"};

struct EvalFlags {
  std::string delta, u, v, input, scalar = "double", add_policy = "guard-digit";
  CLI::Option* delta_opt = nullptr;
  CLI::Option* u_opt = nullptr;
  CLI::Option* v_opt = nullptr;
  CLI::Option* input_opt = nullptr;
  ToleranceFlags tolerance;
  bool json = false;
};

/// One validated pair; line is its 1-based line in --input, 0 when it came from flags.
struct PairInput {
  int line = 0;
  Number delta;
  std::array<Number, 3> u;
  std::array<Number, 3> v;
};

/// hfp32/hfp64: the AP-101's hexadecimal short and long formats (flight/hfp.hpp).
using properties::Scalar;

Scalar parse_scalar(const std::string& text) {
  if (const auto s = properties::parse_scalar(text)) return *s;
  reject("--scalar", text, "unknown scalar type", scalar_accepted());
}

/// The hexadecimal formats' add/subtract reading (flight/hfp.hpp); ignored by IEEE scalars.
flight::AddPolicy parse_add_policy(const std::string& text) {
  if (text == "guard-digit") return flight::AddPolicy::guard_digit;
  if (text == "wide") return flight::AddPolicy::wide;
  reject("--add-policy", text, "unknown add/subtract policy", kAddPolicyAccepted);
}

std::string_view scalar_name(Scalar s) { return properties::name(s); }

/// Parses one CSV data line; where names the file and line for messages.
PairInput parse_csv_line(const std::string& where, int line, std::string_view text) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const auto comma = text.find(',', start);
    fields.push_back(
        trim(text.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (fields.size() != kFields.size())
    reject(where, text, "has " + std::to_string(fields.size()) + " comma-separated fields, not 7",
           "lines delta,ux,uy,uz,vx,vy,vz");
  const auto field_where = [&](std::size_t i) {
    return where + " field " + std::string(kFields[i]);
  };
  PairInput p;
  p.line = line;
  p.delta = parse_delta(field_where(0), fields[0]);
  for (std::size_t i = 0; i < 3; ++i) {
    p.u[i] = parse_component(field_where(1 + i), fields[1 + i]);
    p.v[i] = parse_component(field_where(4 + i), fields[4 + i]);
  }
  const auto joined = [&](std::size_t first) {
    return std::string(fields[first]) + "," + std::string(fields[first + 1]) + "," +
           std::string(fields[first + 2]);
  };
  check_vector(where + " fields ux,uy,uz", joined(1), p.u);
  check_vector(where + " fields vx,vy,vz", joined(4), p.v);
  return p;
}

/// The header rule: the first content line is a header when its first field (trimmed) is
/// one of the column names, letter case ignored. Anything else, a hex word X'...' included,
/// is data.
bool is_header(std::string_view text) {
  const std::string_view first = trim(text.substr(0, text.find(',')));
  return std::any_of(kFields.begin(), kFields.end(), [&](std::string_view name) {
    return first.size() == name.size() &&
           std::equal(first.begin(), first.end(), name.begin(),
                      [](char a, char b) { return (a | 0x20) == b; });
  });
}

/// Reads --input one line at a time, never more than one line held: blank lines and lines
/// starting with '#' are skipped, a first content line that is_header is skipped, every
/// other line is a pair. A line over kMaxInputLineBytes or an input over kMaxInputBytes is
/// refused when it is reached (a regular file's size before anything is read).
class CsvReader {
 public:
  CsvReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  /// The next pair, or nullopt at the end of the input. Throws UsageError.
  std::optional<PairInput> next() {
    std::string raw;
    while (read_line(raw)) {
      const std::string_view text = trim(raw);
      if (text.empty() || text.front() == '#') continue;
      const bool header = !content_seen_ && is_header(text);
      content_seen_ = true;
      if (header) continue;
      return parse_csv_line(where(), line_, text);
    }
    if (in_.bad()) reject("--input", name_, "read error", kInputAccepted);
    return std::nullopt;
  }

  /// Back to the first line (a seekable input's second pass).
  void rewind(std::istream::pos_type start) {
    in_.clear();
    in_.seekg(start);
    line_ = 0;
    bytes_ = 0;
    content_seen_ = false;
  }

 private:
  std::string where() const {
    return "--input '" + printable(name_) + "' line " + std::to_string(line_);
  }

  bool read_line(std::string& raw) {
    raw.clear();
    std::streambuf* sb = in_.rdbuf();
    using traits = std::streambuf::traits_type;
    bool any = false;
    for (;;) {
      const traits::int_type c = sb->sbumpc();
      if (traits::eq_int_type(c, traits::eof())) {
        if (any) ++line_;
        return any;
      }
      if (!any) any = true;
      if (++bytes_ > kMaxInputBytes)
        reject("--input", name_,
               "longer than " + std::to_string(kMaxInputBytes) + " bytes (stopped at line " +
                   std::to_string(line_ + 1) + ")",
               kInputSizeAccepted);
      if (traits::to_char_type(c) == '\n') {
        ++line_;
        return true;
      }
      if (raw.size() == kMaxInputLineBytes) {
        ++line_;
        reject(where(), raw, "longer than " + std::to_string(kMaxInputLineBytes) + " bytes",
               "lines of at most " + std::to_string(kMaxInputLineBytes) + " bytes");
      }
      raw.push_back(traits::to_char_type(c));
    }
  }

  std::istream& in_;
  std::string name_;
  int line_ = 0;
  std::uintmax_t bytes_ = 0;
  bool content_seen_ = false;
};

/// Where the pairs come from: the flags (one pair) or --input. A seekable input (a regular
/// file, or stdin redirected from one) is validated whole in a first pass and evaluated in
/// a second, so a bad line prints nothing; a pipe or terminal is validated line by line
/// just before each pair is evaluated. Either way one line is held at a time.
class PairSource {
 public:
  PairSource(const EvalFlags& f, std::istream& in) {
    if (f.input_opt->count() == 0) {
      PairInput p;
      p.delta = parse_delta("--delta", required_flag(f.delta_opt, f.delta, kDeltaAccepted));
      p.u = parse_vector("--u", required_flag(f.u_opt, f.u, kVectorAccepted));
      p.v = parse_vector("--v", required_flag(f.v_opt, f.v, kVectorAccepted));
      single_ = std::move(p);
      return;
    }
    for (const CLI::Option* o : {f.delta_opt, f.u_opt, f.v_opt})
      if (o->count() > 0)
        throw UsageError("--input '" + printable(f.input) + "' with " + o->get_name() +
                         ": both given; accepted: either --input FILE or --delta, --u and --v");
    std::istream* stream = &in;
    bool seekable = false;
    if (f.input != "-") {
      std::error_code ec;
      const auto status = std::filesystem::status(f.input, ec);
      if (std::filesystem::is_directory(status))
        reject("--input", f.input, "is a directory", kInputAccepted);
      file_.open(f.input, std::ios::binary);
      if (!file_) reject("--input", f.input, "cannot open file", kInputAccepted);
      stream = &file_;
      seekable = std::filesystem::is_regular_file(status);
    }
    start_ = stream->tellg();
    seekable = seekable || start_ != std::istream::pos_type(-1);
    if (seekable) {
      stream->seekg(0, std::ios::end);
      const auto end = stream->tellg();
      stream->seekg(start_);
      if (end != std::istream::pos_type(-1) &&
          static_cast<std::uintmax_t>(end - start_) > kMaxInputBytes)
        reject("--input", f.input,
               "is " + std::to_string(static_cast<std::uintmax_t>(end - start_)) +
                   " bytes, over the limit of " + std::to_string(kMaxInputBytes),
               kInputSizeAccepted);
    }
    reader_.emplace(*stream, f.input);
    if (seekable) {
      std::size_t n = 0;
      while (reader_->next()) ++n;
      if (n == 0) reject("--input", f.input, "no data lines", kInputAccepted);
      reader_->rewind(start_);
    }
    name_ = f.input;
  }

  std::optional<PairInput> next() {
    if (!reader_) return std::exchange(single_, std::nullopt);
    std::optional<PairInput> p = reader_->next();
    if (!p && count_ == 0) reject("--input", name_, "no data lines", kInputAccepted);
    if (p) ++count_;
    return p;
  }

 private:
  std::optional<PairInput> single_;
  std::ifstream file_;
  std::optional<CsvReader> reader_;
  std::istream::pos_type start_ = 0;
  std::string name_;
  std::size_t count_ = 0;
};

/// TOL12 as decimal text for the variants: the user's own text, or the oracle's certified
/// cos(lambda_ideal * interval). Never through a double: each variant rounds it once.
std::string variant_tol12(const ToleranceFlags::Parsed& p) {
  if (p.tolerance.tol12) return p.tolerance.tol12->text;
  // 40 digits so that rounding this text into long double (64-bit significand, ~19.3
  // digits) equals rounding the exact cosine except within 1e-40 of a rounding boundary.
  const int digits = std::max(p.digits, 40);
  // TOL12 does not depend on delta; eq. (4) is evaluated at delta = 0.
  const oracle::MemoAnswer a = oracle::memo(oracle::MemoQuery{
      *oracle::Exact::parse_decimal("0"), p.tolerance.to_oracle(), p.interval.exact, digits});
  if (!a.tol12.certified)
    throw OracleFailure("the oracle could not certify TOL12 = cos(" +
                        p.tolerance.lambda_ideal->text + " deg/s * " + p.interval.text +
                        " s): " + a.tol12.note);
  return a.tol12.decimal;
}

struct VariantResult {
  std::string name;
  std::string_view los;
  double los_value;
  double angle_rad;
  std::string los_text;  ///< shortest round-trip text in the variant's own scalar
  std::string angle_text;
  bool accepted;
};

/// A value as the reader checks it: shortest round-trip text for IEEE types; the hex word
/// and its exact decimal for the hexadecimal formats.
template <class T>
std::string value_text(const T& x) {
  if constexpr (variants::is_hfp_v<T>)
    return flight::hex_word(x) + "=" + flight::exact_decimal(x);
  else if constexpr (std::is_same_v<T, variants::Mp>)
    return x.str(std::numeric_limits<T>::max_digits10);  // round-trip digits, general form
  else
    return fmt::format("{}", x);
}

template <class T>
std::vector<VariantResult> run_variants(const PairInput& p, const std::string& tol12) {
  using variants::from_decimal;
  const variants::Thresholds<T> th = variants::make_thresholds<T>(tol12);
  const T delta = from_decimal<T>(p.delta.text);
  const variants::Vec3<T> u(from_decimal<T>(p.u[0].text), from_decimal<T>(p.u[1].text),
                            from_decimal<T>(p.u[2].text));
  const variants::Vec3<T> v(from_decimal<T>(p.v[0].text), from_decimal<T>(p.v[1].text),
                            from_decimal<T>(p.v[2].text));
  std::vector<VariantResult> out;
  for (const variants::Entry& e : variants::registry().entries()) {
    const variants::PairOutcome<T> r = variants::run_pair<T>(e, delta, u, v, th);
    out.push_back(VariantResult{std::string(e.name), variants::to_string(e.kind()),
                                static_cast<double>(r.los_value), static_cast<double>(r.angle),
                                value_text(r.los_value), value_text(r.angle), r.accepted});
  }
  return out;
}

std::vector<VariantResult> run_variants(Scalar s, const PairInput& p, const std::string& tol12) {
  return properties::dispatch(s, [&](auto zero) { return run_variants<decltype(zero)>(p, tol12); });
}

oracle::PairAnswer run_oracle(const PairInput& p, const ToleranceFlags::Parsed& t) {
  return oracle::pair(oracle::PairQuery{p.delta.exact,
                                        t.tolerance.to_oracle(),
                                        t.interval.exact,
                                        {p.u[0].exact, p.u[1].exact, p.u[2].exact},
                                        {p.v[0].exact, p.v[1].exact, p.v[2].exact},
                                        t.digits});
}

Json texts(const std::array<Number, 3>& v) {
  return Json::array({v[0].text, v[1].text, v[2].text});
}

Json pair_json(const PairInput& p, int digits, Scalar s, const std::string& tol12,
               const std::vector<VariantResult>& vr, const oracle::PairAnswer& o) {
  Json input;
  if (p.line > 0) input["line"] = p.line;
  input["delta_rad"] = input_json(p.delta, digits);
  input["u"] = texts(p.u);
  input["v"] = texts(p.v);
  Json list = Json::array();
  for (const VariantResult& r : vr)
    list.push_back(Json{{"name", r.name},
                        {"scalar", scalar_name(s)},
                        {"los_quantity", r.los},
                        {"los_value", r.los_value},
                        {"angle_rad", r.angle_rad},
                        {"accepted", r.accepted}});
  Json truth;
  truth["true_angle_rad"] = certified_json(o.true_angle_rad);
  truth["true_rate_deg_s"] = certified_json(o.true_rate_deg_s);
  truth["accepted"] = o.accepted ? Json(*o.accepted) : Json(nullptr);
  Json j;
  j["input"] = std::move(input);
  j["variant_tol12"] = tol12;
  j["variants"] = std::move(list);
  j["oracle"] = std::move(truth);
  return j;
}

std::string verdict(bool accepted) { return accepted ? "accept" : "reject"; }

std::string certified_text(const oracle::Certified& c) {
  std::string s = c.decimal + " (" + std::to_string(c.certified_digits) + " digits certified)";
  if (!c.certified) s += " NOT CERTIFIED: " + c.note;
  return s;
}

std::string pair_text(const PairInput& p, std::size_t index, Scalar s,
                      const std::vector<VariantResult>& vr, const oracle::PairAnswer& o) {
  const auto vec = [](const std::array<Number, 3>& v) {
    return "(" + v[0].text + ", " + v[1].text + ", " + v[2].text + ")";
  };
  std::string out = "pair " + std::to_string(index + 1);
  if (p.line > 0) out += " (line " + std::to_string(p.line) + ")";
  out += ": delta = " + p.delta.text + " rad, u = " + vec(p.u) + ", v = " + vec(p.v) + "\n";
  std::vector<std::vector<std::string>> rows{
      {"variant", "scalar", "los", "los_value", "angle_rad", "verdict"}};
  for (const VariantResult& r : vr)
    rows.push_back({r.name, std::string(scalar_name(s)), std::string(r.los), r.los_text,
                    r.angle_text, verdict(r.accepted)});
  out += format_table(rows, "  ");
  out += "  oracle true angle: " + certified_text(o.true_angle_rad) + " rad\n";
  out += "  oracle true rate:  " + certified_text(o.true_rate_deg_s) + " deg/s\n";
  out +=
      "  oracle verdict:    " +
      (o.accepted ? verdict(*o.accepted)
                  : std::string("undecidable (angle equals the limit to every certified digit)")) +
      "\n";
  return out;
}

/// The largest |‖v‖ − 1| an end point may have before eval warns. The variants use the
/// vectors as given (the flight code does: the star tracker delivers unit vectors) while the
/// oracle normalizes them, so a stretch e of one end point scales U·V by 1 + e and moves an
/// inner-product variant's accept limit: cos ρ_lim = TOL12 / (1 + e), i.e. ρ_lim² ≈
/// 2 (1 − TOL12) + 2e, a relative change of λ by about e / (2 (1 − TOL12)). The warning fires
/// when that exceeds 1 %: e > 0.02 (1 − TOL12), 5.2e-8 at STS-1 (a unit vector typed to 8
/// significant digits is within it). Below 1e-15 the long-double norm cannot resolve e, so
/// the tolerance never goes below that.
long double norm_tolerance(const std::string& tol12) {
  const long double t = variants::from_decimal<long double>(tol12);
  return std::max(0.02L * (1 - t), 1e-15L);
}

/// |‖v‖ − 1|, from the decimal text in long double.
long double norm_deviation(const std::array<Number, 3>& v) {
  long double sq = 0;
  for (const Number& c : v) {
    const long double x = variants::from_decimal<long double>(c.text);
    sq += x * x;
  }
  return std::abs(sq - 1) / (std::sqrt(sq) + 1);  // |‖v‖ − 1| without cancellation
}

/// One line on stderr per pair whose end points are not unit vectors.
void warn_if_not_unit(std::ostream& err, const PairInput& p, std::size_t index,
                      const std::string& tol12) {
  const long double tol = norm_tolerance(tol12), du = norm_deviation(p.u), dv = norm_deviation(p.v);
  if (du <= tol && dv <= tol) return;
  std::string which;
  if (du > tol) which += fmt::format("| |u| - 1 | = {:.3g}", static_cast<double>(du));
  if (dv > tol)
    which +=
        (which.empty() ? "" : ", ") + fmt::format("| |v| - 1 | = {:.3g}", static_cast<double>(dv));
  err << "dpcheck eval: warning: pair " << index + 1
      << (p.line > 0 ? " (line " + std::to_string(p.line) + ")" : std::string()) << ": " << which
      << fmt::format(" exceeds {:.3g} = 0.02 (1 - TOL12)", static_cast<double>(tol))
      << "; measurement vectors are unit vectors: the variants use them as given, the oracle "
         "normalizes them\n";
}

}  // namespace

Command make_eval_command() {
  return Command{
      "eval",
      "Run end-point pairs through every registered variant beside the oracle truth. Exit 0: "
      "every oracle value proven; 1: the oracle could not prove one; 2: bad usage or input "
      "(nothing printed)",
      [](CLI::App& sub) -> Action {
        auto f = std::make_shared<EvalFlags>();
        f->delta_opt = non_empty(
            sub.add_option("--delta", f->delta, "DP nonorthogonality angle in rad, |delta| < 0.5")
                ->type_name("RAD"),
            std::string(kDeltaAccepted));
        f->u_opt = non_empty(sub.add_option("--u", f->u,
                                            "first end-point vector as measured (nav-base frame, "
                                            "before the DP matrix), X,Y,Z; need not be unit length")
                                 ->type_name("X,Y,Z"),
                             std::string(kVectorAccepted));
        f->v_opt = non_empty(
            sub.add_option("--v", f->v, "last end-point vector, X,Y,Z")->type_name("X,Y,Z"),
            std::string(kVectorAccepted));
        f->input_opt =
            non_empty(sub.add_option("--input", f->input,
                                     "CSV of pairs instead of --delta/--u/--v, - for stdin")
                          ->type_name("FILE"),
                      std::string(kInputAccepted));
        f->tolerance.add_to(sub);
        non_empty(sub.add_option("--scalar", f->scalar,
                                 "variant arithmetic: float, double (default), long-double, mp50 "
                                 "(50 decimal digits), or the AP-101's hexadecimal hfp32 (short) "
                                 "or hfp64 (long)")
                      ->type_name("TYPE"),
                  scalar_accepted());
        non_empty(sub.add_option("--add-policy", f->add_policy,
                                 "hfp32/hfp64 add and subtract: guard-digit (one guard digit, "
                                 "S/360; default) or wide (exact sum truncated once)")
                      ->type_name("POLICY"),
                  std::string(kAddPolicyAccepted));
        sub.add_flag("--json", f->json, "one JSON object per pair, one per line");
        sub.footer(
            "--input CSV: each data line is delta,ux,uy,uz,vx,vy,vz (plain decimals, spaces around "
            "fields allowed). Blank lines and lines starting with # are skipped; the first other "
            "line is a header if its first field is a column name. A regular file (or stdin "
            "redirected from one) is validated whole before anything is printed; from a pipe each "
            "line is validated as it is reached, and each pair is printed as it is evaluated. An "
            "error names the line. Nonzero numbers must lie within 1e-300..1e300 in magnitude; "
            "vector components within 1e15, the largest >= 1e-15. Lines of at most 4096 bytes, "
            "inputs of at most 1 GiB.\n");
        return [f](Io& io) {
          const Scalar scalar = parse_scalar(f->scalar);
          const flight::PolicyScope policy(
              {parse_add_policy(f->add_policy), flight::ConstantPolicy::truncate});
          const ToleranceFlags::Parsed t = f->tolerance.parse();
          PairSource pairs(*f, io.in);
          const std::string tol12 = variant_tol12(t);
          // Each pair is written and flushed as soon as it is evaluated, to stdout itself.
          std::ostream& out = io.stream ? *io.stream : io.out;
          bool certified = true;
          std::size_t i = 0;
          for (std::optional<PairInput> p = pairs.next(); p; p = pairs.next(), ++i) {
            warn_if_not_unit(io.err, *p, i, tol12);
            if (i == 0 && !f->json)
              out << "variants in " << scalar_name(scalar) << " with TOL12 = " << tol12
                  << (t.tolerance.tol12 ? std::string(" (as given)")
                                        : " (oracle cos(" + t.tolerance.lambda_ideal->text +
                                              " deg/s * " + t.interval.text + " s))")
                  << "\n"
                  << "the variants use u and v as given; the oracle normalizes them\n";
            const std::vector<VariantResult> vr = run_variants(scalar, *p, tol12);
            const oracle::PairAnswer o = run_oracle(*p, t);
            certified = certified && o.true_angle_rad.certified && o.true_rate_deg_s.certified;
            if (f->json)
              out << pair_json(*p, t.digits, scalar, tol12, vr, o).dump() << '\n';
            else
              out << "\n" << pair_text(*p, i, scalar, vr, o);
            out.flush();
          }
          return certified ? 0 : 1;
        };
      }};
}

}  // namespace dpcheck::cli
