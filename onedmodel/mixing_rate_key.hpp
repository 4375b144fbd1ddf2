#pragma once
// The library's names of a segregation rate (configs/library/SCHEMA.md): k_<kind> is the long-term rate the
// 1-D model uses; k_<kind>_short_term (the run ended before long-term mixing) and k_<kind>_unresolved (a long-term
// rate within two standard errors of zero) are documentation only; <key>_stderr is a rate's standard error. The
// calibrator writes these names, the library reader and the plots read them, so they are spelled here once.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace tsesim::oned {

enum class RateStanding { long_term, short_term, unresolved };

// In the order a reader prefers them: the rate the 1-D model uses first.
inline constexpr std::array<RateStanding, 3> kRateStandings = {RateStanding::long_term, RateStanding::short_term,
                                                               RateStanding::unresolved};

// "long-term", "short-term", "unresolved": what a table or a plot calls it.
const char* standing_name(RateStanding s);

std::string mixing_rate_key(std::string_view kind, RateStanding s);

struct MixingRateKey {
  std::string kind;
  RateStanding standing = RateStanding::long_term;
  bool is_stderr = false;
};

// The parts of a rate's key, or nothing for a key that is not k_<kind>[_short_term|_unresolved][_stderr].
std::optional<MixingRateKey> parse_mixing_rate_key(std::string_view key);

}  // namespace tsesim::oned
