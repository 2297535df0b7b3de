#include "tie/engine/input_reporter.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "tie/engine/input_error.hpp"

namespace tie::input {

namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string asciiLower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::optional<std::string> suggestion(const std::string& name,
                                      const std::vector<std::string>& known) {
  for (const auto& k : known) {
    if (asciiLower(k) == asciiLower(name)) return k;
  }
  std::optional<std::string> best;
  std::size_t best_d = 3;
  for (const auto& k : known) {
    const std::size_t d = editDistance(name, k);
    if (d < best_d && d < name.size()) best = k, best_d = d;
  }
  return best;
}

std::string orList(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += i + 1 == names.size() ? " or " : ", ";
    s += names[i];
  }
  return s;
}

std::string unknownName(const char* what, const std::string& name,
                        const std::vector<std::string>& known) {
  std::string out = std::string("unknown ") + what + " '" + printable(name) + "'";
  if (const auto s = suggestion(name, known)) return out + " (did you mean '" + *s + "'?)";
  return out + " (expected one of: " + joinNames(known) + ")";
}

void Reporter::note(const std::string& path, int line) {
  if (line > 0) lines_.emplace(path, line);
}

int Reporter::lineOf(std::string path) const {
  while (!path.empty()) {
    const auto it = lines_.find(path);
    if (it != lines_.end()) return it->second;
    const auto cut = path.find_last_of(".[");
    if (cut == std::string::npos) break;
    path.erase(cut);
  }
  return 0;
}

void Reporter::failAt(int line, const std::string& path, const std::string& what) const {
  std::string msg = source_;
  if (line > 0 && show_lines_) msg += ":" + std::to_string(line);
  msg += ": ";
  if (!path.empty()) msg += path + ": ";
  msg += what;
  throw InputError(msg);
}

void Reporter::fail(const std::string& path, const std::string& what) const {
  failAt(lineOf(path), path, what);
}

// ---------------------------------------------------------------------------------------------
// Message text

std::string numberText(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string countOf(Eigen::Index k, const char* one, const char* many) {
  return std::to_string(k) + " " + (k == 1 ? one : many);
}

std::string printable(const std::string& s) {
  constexpr std::size_t kMax = 40;
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (out.size() >= kMax) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::string elementPath(const std::string& path, Eigen::Index i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string elementPath(const std::string& path, Eigen::Index i, Eigen::Index j) {
  return elementPath(elementPath(path, i), j);
}

// ---------------------------------------------------------------------------------------------
// Value checks

void checkLength(const Reporter& r, const Eigen::VectorXd& v, const std::string& path,
                 Eigen::Index expected, const char* why) {
  if (v.size() != expected) {
    r.fail(path, "has " + countOf(v.size(), "entry", "entries") + ", expected " +
                     std::to_string(expected) + " (" + why + ")");
  }
}

namespace {
[[noreturn]] void failNotFinite(const Reporter& r, double v, const std::string& path) {
  r.fail(path, "must be a finite number, got " + numberText(v));
}
}  // namespace

void checkFinite(const Reporter& r, double v, const std::string& path) {
  if (!std::isfinite(v)) failNotFinite(r, v, path);
}

void checkFinite(const Reporter& r, const Eigen::VectorXd& v, const std::string& path) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) failNotFinite(r, v[i], elementPath(path, i));
  }
}

void checkFinite(const Reporter& r, const Eigen::MatrixXd& m, const std::string& path) {
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      if (!std::isfinite(m(i, j))) failNotFinite(r, m(i, j), elementPath(path, i, j));
    }
  }
}

void checkPositive(const Reporter& r, double v, const std::string& path) {
  checkFinite(r, v, path);
  if (!(v > 0.0)) r.fail(path, "must be positive, got " + numberText(v));
}

void checkInRange(const Reporter& r, double v, double lo, double hi, const std::string& path) {
  checkFinite(r, v, path);
  if (v < lo || v > hi) {
    r.fail(path,
           "must be in [" + numberText(lo) + ", " + numberText(hi) + "], got " + numberText(v));
  }
}

void checkAtLeast(const Reporter& r, int v, int min, const std::string& path) {
  if (v < min) {
    r.fail(path, "must be at least " + std::to_string(min) + ", got " + std::to_string(v));
  }
}

void checkNoControlCharacters(const Reporter& r, const std::string& text, const std::string& path,
                              bool allow_newlines) {
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\t' || (allow_newlines && c == '\n')) continue;
    if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "0x%02x", c);
      r.fail(path, std::string("contains the control character ") + buf);
    }
  }
}

}  // namespace tie::input
