#pragma once
// The numeric options of every subcommand, read strictly: the whole text must be the number,
// integers in a closed range (plain decimals: no sign where none makes sense, no exponent, no
// wrap-around, no clamping), real numbers finite and in their range. Every refusal is an
// InputError naming the flag, the text and what was expected, e.g.
// "--trials: '1e30' is not an integer from 1 to 100000". The ranges are rows of the limits table
// (tie/engine/limits.hpp), never numbers of a front end's own.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tie/engine/limits.hpp"

namespace tie::frontend {

// A plain decimal within `limit` (whose min must be >= 0).
std::uint64_t parseUnsigned(std::string_view flag, std::string_view text,
                            const IntegerLimit& limit);
int parseInt(std::string_view flag, std::string_view text, const IntegerLimit& limit);
std::vector<int> parseInts(std::string_view flag, const std::vector<std::string>& texts,
                           const IntegerLimit& limit);
// A seed: a plain decimal from 0 to 2^64 - 1.
std::uint64_t parseSeed(std::string_view flag, std::string_view text);
// Seconds within `limit` ((0, max]).
double parseSeconds(std::string_view flag, std::string_view text, const RealLimit& limit);
// A finite number in [min, max], a range that depends on the input (e.g. a problem's horizon);
// `what` names it in the refusal ("a time", "a cost").
double parseReal(std::string_view flag, std::string_view text, double min, double max,
                 std::string_view what);
// A Slurm time limit: minutes ("90"), "H:MM:SS" or "D-HH:MM:SS"; seconds within
// limits::kSlurmSeconds (one minute to 365 days).
long parseSlurmTime(std::string_view flag, std::string_view text);
// Seconds as a Slurm time limit, "D-HH:MM:SS".
std::string slurmTime(long seconds);

}  // namespace tie::frontend
