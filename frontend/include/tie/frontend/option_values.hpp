#pragma once
// The numeric options of every subcommand, read strictly: the whole text must be the number,
// integers in a closed range (plain decimals: no sign where none makes sense, no exponent, no
// wrap-around, no clamping), real numbers finite and in their range. Every refusal is an
// InputError naming the flag, the text and what was expected, e.g.
// "--trials: '1e30' is not an integer from 1 to 100000". The ranges are the limits of README's
// CLI reference.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace tie::frontend {

// Budgets shared by `tie plan` and `tie study`.
inline constexpr double kMaxSeconds = 1e6;
inline constexpr std::uint64_t kMaxIterations = 1000000000000ull;  // 10^12

std::uint64_t parseUnsigned(std::string_view flag, std::string_view text, std::uint64_t min,
                            std::uint64_t max);
int parseInt(std::string_view flag, std::string_view text, int min, int max);
std::vector<int> parseInts(std::string_view flag, const std::vector<std::string>& texts, int min,
                           int max);
// A seed: a plain decimal from 0 to 2^64 - 1.
std::uint64_t parseSeed(std::string_view flag, std::string_view text);
// Seconds: a finite number > 0 and <= max.
double parseSeconds(std::string_view flag, std::string_view text, double max);
// A finite number in [min, max]; `what` names it in the refusal ("a time", "a cost").
double parseReal(std::string_view flag, std::string_view text, double min, double max,
                 std::string_view what);
// A Slurm time limit: minutes ("90"), "H:MM:SS" or "D-HH:MM:SS"; seconds, at least one minute and
// at most 365 days.
long parseSlurmTime(std::string_view flag, std::string_view text);
// Seconds as a Slurm time limit, "D-HH:MM:SS".
std::string slurmTime(long seconds);

}  // namespace tie::frontend
