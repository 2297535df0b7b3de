#include "tie/frontend/option_values.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tie/engine/input_error.hpp"

namespace tie::frontend {
namespace {

std::string quoted(std::string_view flag, std::string_view text) {
  return std::string(flag) + ": '" + std::string(text) + "'";
}

// Digits only (from_chars alone would accept a leading '-' for signed types).
bool digitsOnly(std::string_view text) {
  if (text.empty()) return false;
  for (const char c : text)
    if (c < '0' || c > '9') return false;
  return true;
}

// "12" -> 12; nullopt-like false for anything that is not a plain decimal within uint64.
bool readUnsigned(std::string_view text, std::uint64_t& value) {
  if (!digitsOnly(text)) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

// The whole text as a finite double (from_chars: no leading '+', no spaces).
bool readReal(std::string_view text, double& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size() &&
         std::isfinite(value);
}

std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

namespace {

std::uint64_t parseUnsigned(std::string_view flag, std::string_view text, std::uint64_t min,
                            std::uint64_t max) {
  std::uint64_t value = 0;
  if (!readUnsigned(text, value) || value < min || value > max)
    throw InputError(quoted(flag, text) + " is not an integer from " + std::to_string(min) +
                     " to " + std::to_string(max));
  return value;
}

}  // namespace

std::uint64_t parseUnsigned(std::string_view flag, std::string_view text,
                            const IntegerLimit& limit) {
  // Every range of the options is non-negative (a seed has its own parser).
  return parseUnsigned(flag, text, std::uint64_t(limit.min), std::uint64_t(limit.max));
}

int parseInt(std::string_view flag, std::string_view text, const IntegerLimit& limit) {
  return static_cast<int>(parseUnsigned(flag, text, limit));
}

std::vector<int> parseInts(std::string_view flag, const std::vector<std::string>& texts,
                           const IntegerLimit& limit) {
  std::vector<int> out;
  for (const std::string& t : texts) out.push_back(parseInt(flag, t, limit));
  return out;
}

std::uint64_t parseSeed(std::string_view flag, std::string_view text) {
  return parseUnsigned(flag, text, 0, std::numeric_limits<std::uint64_t>::max());
}

double parseSeconds(std::string_view flag, std::string_view text, const RealLimit& limit) {
  double value = 0.0;
  if (!readReal(text, value) || !limit.contains(value))
    throw InputError(quoted(flag, text) + " is not a number of seconds greater than " +
                     shortNumber(limit.min) + " and at most " + shortNumber(limit.max));
  return value;
}

double parseReal(std::string_view flag, std::string_view text, double min, double max,
                 std::string_view what) {
  double value = 0.0;
  if (!readReal(text, value) || value < min || value > max)
    throw InputError(quoted(flag, text) + " is not " + std::string(what) + " from " +
                     shortNumber(min) + " to " + shortNumber(max));
  return value;
}

long parseSlurmTime(std::string_view flag, std::string_view text) {
  auto refuse = [&]() -> long {
    throw InputError(quoted(flag, text) +
                     " is not a time limit of minutes, H:MM:SS or D-HH:MM:SS from 1 minute to "
                     "365 days");
  };
  std::uint64_t days = 0, hours = 0, minutes = 0, seconds = 0;
  std::string_view rest = text;
  if (const auto dash = rest.find('-'); dash != std::string_view::npos) {
    if (!readUnsigned(rest.substr(0, dash), days)) refuse();
    rest = rest.substr(dash + 1);
  }
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t colon = rest.find(':', start);
    parts.push_back(rest.substr(start, colon - start));
    if (colon == std::string_view::npos) break;
    start = colon + 1;
  }
  if (parts.size() == 1 && text.find('-') == std::string_view::npos) {
    if (!readUnsigned(parts[0], minutes)) refuse();
  } else if (parts.size() == 3) {
    if (!readUnsigned(parts[0], hours) || !readUnsigned(parts[1], minutes) ||
        !readUnsigned(parts[2], seconds) || parts[1].size() != 2 || parts[2].size() != 2 ||
        minutes > 59 || seconds > 59 || (text.find('-') != std::string_view::npos && hours > 23))
      refuse();
  } else {
    refuse();
  }
  constexpr auto kMax = std::uint64_t(limits::kSlurmSeconds.max);
  if (days > kMax / 86400 || hours > kMax / 3600 || minutes > kMax / 60) refuse();
  const std::uint64_t total = days * 86400 + hours * 3600 + minutes * 60 + seconds;
  if (!limits::kSlurmSeconds.contains(std::int64_t(total))) refuse();
  return static_cast<long>(total);
}

std::string slurmTime(long seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld-%02ld:%02ld:%02ld", seconds / 86400, seconds / 3600 % 24,
                seconds / 60 % 60, seconds % 60);
  return buf;
}

}  // namespace tie::frontend
