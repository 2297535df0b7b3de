#pragma once
// The one way the batched kernels take batches. Every kernel reads its states through a
// StatesView and BatchedSampler writes through a SampleOutputView; both are non-owning views of
// caller-owned memory whose sizes are checked once, when the view is built (a kernel then checks
// only that the views fit its library and each other). Eigen-free, so that the AVX-512
// translation units can include it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

namespace tie::kernels {

// `count` states of dimension n, state j at data[j * n .. j * n + n): the column-major storage of
// an n x count Eigen::MatrixXd (one state per column), or count rows of a row-major array.
// T is double (MutableStatesView, written by a kernel) or const double (StatesView).
template <class T>
class BasicStatesView {
 public:
  // Throws std::invalid_argument unless dimension >= 1 and data.size() == count * dimension.
  BasicStatesView(std::span<T> data, int dimension, std::size_t count);
  // A mutable view is also a read-only one.
  template <class U>
  requires std::is_same_v<T, const U> BasicStatesView(const BasicStatesView<U>& other)
      : data_(other.data()), dimension_(other.dimension()), count_(other.count()) {}

  int dimension() const { return dimension_; }
  std::size_t count() const { return count_; }
  std::span<T> data() const { return data_; }
  T* state(std::size_t j) const { return data_.data() + j * std::size_t(dimension_); }

 private:
  std::span<T> data_;
  int dimension_;
  std::size_t count_;
};

using StatesView = BasicStatesView<const double>;
using MutableStatesView = BasicStatesView<double>;
extern template class BasicStatesView<const double>;
extern template class BasicStatesView<double>;

// Where BatchedSampler writes count = t.size() samples: sample j is state j of x, drawn at time
// t[j]; fallback[j] = 1 if it is the uniform draw over the state bounds after the sampler's
// attempts failed; attempts[j] = the successful attempt (1-based; for a fallback n_s, or for the
// uniform sampler the points drawn); candidates[j] = the points drawn from proposals
// (InformedSample::candidates). candidates may be left out (empty): then it is not written.
class SampleOutputView {
 public:
  // Throws std::invalid_argument unless x has t.size() * dimension values (see BasicStatesView)
  // and fallback, attempts (and candidates, when given) have t.size() entries each.
  SampleOutputView(std::span<double> x, int dimension, std::span<double> t,
                   std::span<std::uint8_t> fallback, std::span<std::int32_t> attempts,
                   std::span<std::int32_t> candidates = {});

  std::size_t count() const { return t_.size(); }
  const MutableStatesView& x() const { return x_; }
  std::span<double> t() const { return t_; }
  std::span<std::uint8_t> fallback() const { return fallback_; }
  std::span<std::int32_t> attempts() const { return attempts_; }
  std::span<std::int32_t> candidates() const { return candidates_; }
  // Writes candidates[j] if the view has candidates.
  void setCandidates(std::size_t j, std::int32_t value) const {
    if (!candidates_.empty()) candidates_[j] = value;
  }

 private:
  MutableStatesView x_;
  std::span<double> t_;
  std::span<std::uint8_t> fallback_;
  std::span<std::int32_t> attempts_;
  std::span<std::int32_t> candidates_;
};

}  // namespace tie::kernels
