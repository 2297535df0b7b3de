// The engine's own arithmetic for the rare cases a kernel must not decide by itself. Compiled with
// the project's flags (same as the engine), never on a hot path.
#include <Eigen/Dense>

#include "engine_arithmetic.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/time_informed_sampler.hpp"

namespace tie::kernels::detail {

namespace {
Eigen::VectorXd& scratch(int n) {
  thread_local Eigen::VectorXd v;
  if (v.size() != n) v.resize(n);
  return v;
}
}  // namespace

bool engineContains(const ReachLibrary& lib, bool forward, int k, int member, const double* x) {
  Eigen::VectorXd& v = scratch(lib.dimension());
  for (int d = 0; d < lib.dimension(); ++d) v[d] = x[d];
  const ReachSet& set = forward ? lib.forward(k) : lib.backward(k);
  return set.members()[member].contains(v);
}

void oracleSample(const ReachLibrary& lib, const double* lower, const double* upper, int n_s,
                  bool fused, double T, std::uint64_t seed, std::uint64_t index, double* x,
                  double* t, std::uint8_t* fallback, std::int32_t* attempts) {
  const int n = lib.dimension();
  Box box{Eigen::Map<const Eigen::VectorXd>(lower, n), Eigen::Map<const Eigen::VectorXd>(upper, n)};
  TimeInformedSampler sampler(lib, box, n_s, fused ? ProposalKind::fused : ProposalKind::member);
  const InformedSample s = sampler.sample(T, seed, index);
  for (int d = 0; d < n; ++d) x[d] = s.x[d];
  *t = s.t;
  *fallback = s.fallback ? 1 : 0;
  *attempts = s.attempts;
}

}  // namespace tie::kernels::detail
