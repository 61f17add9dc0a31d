// Changes to a spec that admit a design, for a type with none (issue 27, item 3), and the
// certificate that none exists. Plain data: the joints' families give certificates
// (JointFamily::no_design), synthesis gives advice re-checked on the design it found
// (synth/search/advice.hpp).
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vj {

struct Advice {
  std::string field;            // the spec's field as written in the file: "max_size", "channels.ch2.max", ...
  double from = 0.0, to = 0.0;  // its value now and the one advised [the field's unit]
  std::string words;            // the advice for people, with the number and the unit
  bool verified = false;        // re-checked: the design found meets every constraint with this change
                                // (a certificate's advice is exact over the design box instead)
};

// Proof that no design in the spec's box meets the family's constraints, and what admits one.
struct NoDesign {
  std::string reason;           // "Eq. 5.1 needs ch1/ch2 < tan(theta) = 0.577; the channels give at least 0.625"
  std::vector<Advice> advice;
};

// The advice as summary.json and comparison.json carry it: one field, one meaning, in both files.
inline nlohmann::json advice_json(const std::vector<Advice>& advice) {
  nlohmann::json out = nlohmann::json::array();
  for (const Advice& a : advice)
    out.push_back({{"field", a.field}, {"from", a.from}, {"to", a.to}, {"words", a.words}, {"verified", a.verified}});
  return out;
}

// A number rounded away from `v` in the direction asked, to 3 significant digits: advice a
// designer can type, on the safe side of the bound.
inline double round_up3(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return v;
  const double q = std::pow(10.0, std::floor(std::log10(v)) - 2.0);
  return std::ceil(v / q - 1e-9) * q;
}
inline double round_down3(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return v;
  const double q = std::pow(10.0, std::floor(std::log10(v)) - 2.0);
  return std::floor(v / q + 1e-9) * q;
}

}  // namespace vj
