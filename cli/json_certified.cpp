#include "cli/json_certified.hpp"

#include "variants/decimal.hpp"

namespace dpcheck::cli {

Json certified_json(const oracle::Certified& c) {
  Json j;
  j["value"] = c.value;
  j["decimal"] = c.decimal;
  j["certified_digits"] = c.certified_digits;
  j["certified"] = c.certified;
  if (!c.certified) j["note"] = c.note;
  return j;
}

Json input_json(const Number& x, int digits) {
  Json j;
  j["value"] = nearest_double(x);
  j["decimal"] = x.text;
  j["certified_digits"] = digits;
  j["certified"] = true;
  return j;
}

double nearest_double(const Number& x) { return variants::from_decimal<double>(x.text); }

}  // namespace dpcheck::cli
