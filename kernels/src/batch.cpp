// The size checks of the batch views (tie/kernels/batch.hpp), and the kernels' checks that the
// views they are given fit their library and each other (batch_checks.hpp).
#include "tie/kernels/batch.hpp"

#include <stdexcept>
#include <string>

#include "batch_checks.hpp"

namespace tie::kernels {

namespace {
std::string entries(std::size_t count, const char* what) {
  return std::to_string(count) + " " + what;
}
}  // namespace

template <class T>
BasicStatesView<T>::BasicStatesView(std::span<T> data, int dimension, std::size_t count)
    : data_(data), dimension_(dimension), count_(count) {
  if (dimension < 1) {
    throw std::invalid_argument("states view: dimension " + std::to_string(dimension) +
                                " (expected >= 1)");
  }
  if (data.size() != count * std::size_t(dimension)) {
    throw std::invalid_argument("states view: " + entries(data.size(), "values") + " for " +
                                entries(count, "states") + " of dimension " +
                                std::to_string(dimension) + " (expected " +
                                entries(count * std::size_t(dimension), "values") + ")");
  }
}

template class BasicStatesView<const double>;
template class BasicStatesView<double>;

SampleOutputView::SampleOutputView(std::span<double> x, int dimension, std::span<double> t,
                                   std::span<std::uint8_t> fallback,
                                   std::span<std::int32_t> attempts,
                                   std::span<std::int32_t> candidates)
    : x_(x, dimension, t.size()),
      t_(t),
      fallback_(fallback),
      attempts_(attempts),
      candidates_(candidates) {
  const char* per = "one per entry of t";
  detail::checkEntries("sample output view", "fallback", fallback.size(), t.size(), per);
  detail::checkEntries("sample output view", "attempts", attempts.size(), t.size(), per);
  if (!candidates.empty()) {
    detail::checkEntries("sample output view", "candidates", candidates.size(), t.size(), per);
  }
}

namespace detail {

void checkDimension(const char* kernel, const StatesView& states, const PackedLibrary& lib) {
  if (states.dimension() != lib.dimension()) {
    throw std::invalid_argument(std::string(kernel) + ": the states have dimension " +
                                std::to_string(states.dimension()) + ", the library " +
                                std::to_string(lib.dimension()));
  }
}

void checkEntries(const char* kernel, const char* name, std::size_t size, std::size_t expected,
                  const char* per) {
  if (size != expected) {
    throw std::invalid_argument(std::string(kernel) + ": " + name + " has " +
                                entries(size, "entries") + " (expected " +
                                std::to_string(expected) + ", " + per + ")");
  }
}

}  // namespace detail

}  // namespace tie::kernels
