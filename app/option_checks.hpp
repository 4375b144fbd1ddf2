#pragma once
// The checks of command-line values that every subcommand uses. CLI11's own number checks let NaN through (each
// comparison with NaN is false) and print their bounds with std::to_string (DBL_MAX as 309 digits), so every
// number option is checked here, against the same config::Range words as the config files.
#include <CLI/CLI.hpp>

#include "common/config.hpp"

namespace tsesim::app::check {

// A finite number in `r`; the message reads "expected a finite number > 0, found nan".
CLI::Validator number(const config::Range& r);

inline const CLI::Validator Finite = number(config::Range::any());
inline const CLI::Validator Positive = number(config::Range::positive());
inline const CLI::Validator NonNegative = number(config::Range::non_negative());
inline CLI::Validator InRange(double lo, double hi) { return number(config::Range::closed(lo, hi)); }

// An output folder: absent (it is made at the end) or a folder, never a file that the run would fail on at the end.
extern const CLI::Validator OutputFolder;

// A name that becomes part of a path (a machine): one plain file name, so that nothing written under it leaves its
// folder.
extern const CLI::Validator PlainName;

// The most OpenMP threads -j accepts: far above any one machine's cores, below what the runtime fails on.
inline constexpr int kMaxThreads = 1024;

}  // namespace tsesim::app::check
