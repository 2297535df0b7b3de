#pragma once
// The numeric options of `tie study`, read strictly: the whole text must be the number, integers
// in a closed range (no sign where none makes sense, no exponent, no wrap-around, no clamping),
// durations finite and positive. Every refusal is an InputError naming the flag, the text and what
// was expected, e.g. "--trials: '1e30' is not an integer from 1 to 100000".
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace tie::cli::study {

std::uint64_t parseUnsigned(std::string_view flag, std::string_view text, std::uint64_t min,
                            std::uint64_t max);
int parseInt(std::string_view flag, std::string_view text, int min, int max);
std::vector<int> parseInts(std::string_view flag, const std::vector<std::string>& texts, int min,
                           int max);
// Seconds: a finite number > 0 and <= max.
double parseSeconds(std::string_view flag, std::string_view text, double max);
// A Slurm time limit: minutes ("90"), "H:MM:SS" or "D-HH:MM:SS"; seconds, at least one minute and
// at most 365 days.
long parseSlurmTime(std::string_view flag, std::string_view text);
// Seconds as a Slurm time limit, "D-HH:MM:SS".
std::string slurmTime(long seconds);

}  // namespace tie::cli::study
