#include "tie/engine/uniform_time_informed_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "tie/engine/ball_sampler.hpp"
#include "tie/engine/input_error.hpp"

namespace tie {

UniformPairTable::UniformPairTable(const ProposalCache& proposals, double T)
    : cache_(&proposals), T_(T), pairs_(gridPairs(proposals.library(), T)) {
  proposals_.reserve(pairs_.size());
  double max_log = -std::numeric_limits<double>::infinity();
  for (const GridPair& g : pairs_) {
    proposals_.push_back(proposals.get(g.i, g.j));
    if (!proposals_.back().empty()) max_log = std::max(max_log, proposals_.back().log_volume);
  }
  cumulative_.reserve(pairs_.size());
  for (const Proposal& p : proposals_) {
    total_ += p.empty() ? 0.0 : std::exp(p.log_volume - max_log);
    cumulative_.push_back(total_);
  }
}

int UniformPairTable::draw(double u) const {
  const double target = u * total_;
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), target);
  // u < 1, so target < total and some cumulative weight exceeds it (guard against rounding).
  return it == cumulative_.end() ? int(cumulative_.size()) - 1 : int(it - cumulative_.begin());
}

bool UniformPairTable::coveredBefore(const Eigen::VectorXd& x, int p) const {
  const ReachLibrary& lib = cache_->library();
  for (int q = p - 1; q >= 0; --q) {
    const GridPair& g = pairs_[std::size_t(q)];
    if (lib.forward(g.i).contains(x) && lib.backward(g.j).contains(x)) return true;
  }
  return false;
}

UniformTimeInformedSampler::UniformTimeInformedSampler(const ReachLibrary& library,
                                                       Box state_bounds, ProposalKind proposal,
                                                       int max_candidates)
    : proposals_(library, std::move(state_bounds), resolveProposal(SamplerKind::uniform, proposal)),
      max_candidates_(max_candidates) {}

const UniformPairTable& UniformTimeInformedSampler::table(double T) {
  if (!table_ || table_->cost() != T) table_ = std::make_unique<UniformPairTable>(proposals_, T);
  return *table_;
}

InformedSample UniformTimeInformedSampler::sample(double T, std::uint64_t seed,
                                                  std::uint64_t index) {
  RandomStream rng(seed, index);
  return sample(T, rng);
}

InformedSample UniformTimeInformedSampler::sample(double T, RandomStream& rng) {
  ++calls_;
  const UniformPairTable& tab = table(T);
  InformedSample out;
  for (int attempt = 1; attempt <= max_candidates_ && !tab.empty(); ++attempt) {
    const int p = tab.draw(rng.uniform());
    const Proposal& prop = tab.proposal(p);
    const GridPair& g = tab.pairs()[std::size_t(p)];
    prop.draw(rng, out.x);
    ++out.candidates;
    if (!proposals_.accepts(g.i, g.j, prop, out.x)) continue;
    if (tab.coveredBefore(out.x, p)) {
      ++covered_;
      continue;
    }
    out.t = 0.5 * (g.t_begin + g.t_end);
    out.attempts = attempt;
    candidates_ += std::uint64_t(out.candidates);
    return out;
  }
  candidates_ += std::uint64_t(out.candidates);
  if (!tab.empty()) uniformGuardReached(T, max_candidates_, proposals_.kind());
  ++fallbacks_;  // S(T) is empty: the uniform sample of the bounds of lines 14-15
  const Box& bounds = proposals_.bounds();
  out.x = sampleBox(rng, bounds.lower, bounds.upper);
  out.t = 0.5 * T;  // no pair: the middle of [0, T]
  out.fallback = true;
  out.attempts = out.candidates;
  return out;
}

void uniformGuardReached(double T, int max_candidates, ProposalKind proposal) {
  char cost[32];
  std::snprintf(cost, sizeof cost, "%.6g", T);
  throw EngineError("uniform sampler: no point of S(T) among the " +
                    std::to_string(max_candidates) + " candidates of a sample (T = " + cost + ", " +
                    toString(proposal) +
                    " proposals): it reached its guard, which a sample must not reach" +
                    (proposal == ProposalKind::member ? " (fused proposals keep far more)" : ""));
}

std::unique_ptr<InformedSampler> makeInformedSampler(const ReachLibrary& library,
                                                     const Box& state_bounds,
                                                     const SamplerOptions& options) {
  if (options.sampler == SamplerKind::uniform)
    return std::make_unique<UniformTimeInformedSampler>(library, state_bounds, options.proposal,
                                                        options.max_candidates);
  return std::make_unique<TimeInformedSampler>(library, state_bounds, options.n_s,
                                               options.proposal);
}

}  // namespace tie
