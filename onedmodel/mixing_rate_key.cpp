#include "onedmodel/mixing_rate_key.hpp"

namespace tsesim::oned {
namespace {

constexpr std::string_view suffix_of(RateStanding s) {
  switch (s) {
    case RateStanding::short_term: return "_short_term";
    case RateStanding::unresolved: return "_unresolved";
    case RateStanding::long_term: break;
  }
  return "";
}

bool strip_suffix(std::string_view& s, std::string_view tail) {
  if (tail.empty() || s.size() < tail.size() || s.substr(s.size() - tail.size()) != tail) return false;
  s.remove_suffix(tail.size());
  return true;
}

}  // namespace

const char* standing_name(RateStanding s) {
  switch (s) {
    case RateStanding::short_term: return "short-term";
    case RateStanding::unresolved: return "unresolved";
    case RateStanding::long_term: break;
  }
  return "long-term";
}

std::string mixing_rate_key(std::string_view kind, RateStanding s) {
  std::string key = "k_";
  key += kind;
  key += suffix_of(s);
  return key;
}

std::optional<MixingRateKey> parse_mixing_rate_key(std::string_view key) {
  constexpr std::string_view prefix = "k_";
  if (key.size() <= prefix.size() || key.substr(0, prefix.size()) != prefix) return std::nullopt;
  key.remove_prefix(prefix.size());
  MixingRateKey k;
  k.is_stderr = strip_suffix(key, "_stderr");
  for (const RateStanding s : kRateStandings)
    if (strip_suffix(key, suffix_of(s))) k.standing = s;
  if (key.empty()) return std::nullopt;
  k.kind = key;
  return k;
}

}  // namespace tsesim::oned
