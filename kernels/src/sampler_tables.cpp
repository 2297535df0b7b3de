// The per-T tables of the batched samplers (sampler_proposals.hpp), from the engine's own objects:
// ProposalCache for every pair's proposal (so that the kernels draw from exactly the regions the
// scalar references draw from), UniformPairTable for the uniform sampler's pairs and weights.
// Built before the sampling phase; the fused proposals of a table are computed in parallel for a
// parallel call (ProposalCache is thread-safe, and a proposal is a pure function of its pair).
#include "sampler_tables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tie/engine/reach_library.hpp"
#include "tie/engine/uniform_time_informed_sampler.hpp"
#include "tie/kernels/parallel.hpp"

namespace tie::kernels::detail {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// Packs proposals; the numbers of fused regions go to one array whose pointers are set at the
// end (finish), once it no longer grows.
class Packer {
 public:
  explicit Packer(const PackedLibrary& lib) : lib_(lib) {}

  void add(const Proposal& prop, int kf, int kb, PackedProposal& out) {
    const int n = lib_.dimension(), P = lib_.paddedDimension();
    out = PackedProposal{};
    out.kf = kf;
    out.kb = kb;
    Offsets o;
    if (prop.ellipsoid) {
      out.shape = PackedProposal::kEllipsoid;
      if (prop.skip >= 0) {  // a member: its centre and factor are in the packed library
        out.skip_forward = prop.skip_forward;
        out.skip = prop.skip;
        const PackedSets& S = prop.skip_forward ? lib_.forward() : lib_.backward();
        const int k = prop.skip_forward ? kf : kb;
        out.q = S.centerOf(k, P);
        out.L = S.cholOf(k, n, P);
        out.factor_norm = S.chol_fro[std::size_t(k)];
        out.center_abs_max = S.center_abs_max[std::size_t(k)];
      } else {
        const Ellipsoid& e = *prop.ellipsoid;
        o.q = append(P);
        for (int i = 0; i < n; ++i) numbers_[o.q + std::size_t(i)] = e.center()[i];
        o.L = append(std::size_t(n) * P);
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) numbers_[o.L + std::size_t(j) * P + i] = e.chol()(i, j);
        out.factor_norm = e.chol().norm();
        out.center_abs_max = e.center().cwiseAbs().maxCoeff();
      }
    } else if (prop.box) {
      out.shape = PackedProposal::kBox;
      o.lo = append(std::size_t(n));
      o.hi = append(std::size_t(n));
      for (int i = 0; i < n; ++i) {
        numbers_[o.lo + std::size_t(i)] = prop.box->lower[i];
        numbers_[o.hi + std::size_t(i)] = prop.box->upper[i];
      }
    }
    pending_.push_back({&out, o});
  }

  // Moves the numbers into `storage` and points the proposals at them.
  void finish(AlignedVector<double>& storage) {
    storage.assign(numbers_.begin(), numbers_.end());
    const auto at = [&](std::size_t off) { return off == kNone ? nullptr : storage.data() + off; };
    for (const auto& [prop, o] : pending_) {
      if (o.q != kNone) prop->q = at(o.q), prop->L = at(o.L);
      if (o.lo != kNone) prop->lo = at(o.lo), prop->hi = at(o.hi);
    }
    pending_.clear();
    numbers_.clear();
  }

 private:
  struct Offsets {
    std::size_t q = kNone, L = kNone, lo = kNone, hi = kNone;
  };
  std::size_t append(std::size_t count) {
    const std::size_t off = numbers_.size();
    numbers_.resize(off + count, 0.0);
    return off;
  }
  const PackedLibrary& lib_;
  std::vector<double> numbers_;
  std::vector<std::pair<PackedProposal*, Offsets>> pending_;
};

// cache.get for every pair, in order or in parallel within the current arena. The same either way:
// ProposalCache is thread-safe and a fused proposal is a pure function of its pair, bit for bit
// wherever it is computed (the engine is built with EIGEN_UNALIGNED_VECTORIZE=0, so Eigen's
// products do not round differently at other heap addresses; engine/CMakeLists.txt). Fills the
// cache, so that the sequential reads that follow are hits.
std::vector<Proposal> proposalsOf(const ProposalCache& cache, const std::vector<GridPair>& pairs,
                                  bool parallel) {
  std::vector<Proposal> out(pairs.size());
  const auto get = [&](std::size_t p) { out[p] = cache.get(pairs[p].i, pairs[p].j); };
  if (parallel) {
    parallelJobs(pairs.size(), 4, get);
  } else {
    for (std::size_t p = 0; p < pairs.size(); ++p) get(p);
  }
  return out;
}

// The coverage arrays of a uniform table (see ProposalTable).
void packCoverage(const PackedLibrary& lib, ProposalTable& tab) {
  const int n = lib.dimension(), tri = n * (n + 1) / 2;
  const int pairs = int(tab.pairs.size());
  const int Qp = roundUp(std::max(pairs, 1), 16);
  tab.padded_pairs = Qp;
  const auto fill = [&](AlignedVector<double>& v, int rows, double pad) {
    v.assign(std::size_t(rows) * Qp, pad);
  };
  fill(tab.f_center, n, 1e150);  // far away and finite: padding never passes, no inf - inf
  fill(tab.b_center, n, 1e150);
  fill(tab.f_half, n, -1.0);
  fill(tab.b_half, n, -1.0);
  fill(tab.f_first, tri, 0.0);
  fill(tab.b_first, tri, 0.0);
  fill(tab.f_outer2, 1, -1.0);
  fill(tab.b_outer2, 1, -1.0);
  fill(tab.f_inner2, 1, -1.0);
  fill(tab.b_inner2, 1, -1.0);
  const int P = lib.paddedDimension();
  for (int p = 0; p < pairs; ++p) {
    for (int side = 0; side < 2; ++side) {
      const bool forward = side == 0;
      const PackedSets& S = forward ? lib.forward() : lib.backward();
      const int k = forward ? tab.pairs[std::size_t(p)].kf : tab.pairs[std::size_t(p)].kb;
      const std::size_t Kp = std::size_t(S.padded_count);
      AlignedVector<double>& center = forward ? tab.f_center : tab.b_center;
      AlignedVector<double>& half = forward ? tab.f_half : tab.b_half;
      AlignedVector<double>& first = forward ? tab.f_first : tab.b_first;
      for (int d = 0; d < n; ++d) {
        center[std::size_t(d) * Qp + p] = S.centerOf(k, P)[d];
        half[std::size_t(d) * Qp + p] = S.halfwidth_soa[std::size_t(d) * Kp + k];
      }
      for (int t = 0; t < tri; ++t) first[std::size_t(t) * Qp + p] = S.first_soa[t * Kp + k];
      (forward ? tab.f_outer2 : tab.b_outer2)[std::size_t(p)] = S.outer2[std::size_t(k)];
      (forward ? tab.f_inner2 : tab.b_inner2)[std::size_t(p)] = S.inner2[std::size_t(k)];
    }
  }
}

}  // namespace

std::shared_ptr<const ProposalTable> buildPaperTable(const ProposalSource& source, double T,
                                                     bool parallel) {
  const PackedLibrary& lib = *source.lib;
  const ReachLibrary& engine = lib.library();
  const int last = lib.lastIndex();
  const double delta = lib.delta();
  // The pairs (near(t), near(T - t)) for t in [0, T], grouped by kf: for the cell of kf, every
  // kb between near(T - t) at its ends. A pair that rounding makes Alg. 1 meet outside these is
  // computed when met (proposalOutsideTable).
  std::vector<GridPair> pairs;
  auto tab = std::make_shared<ProposalTable>();
  tab->T = T;
  tab->first_of_kf.assign(std::size_t(last) + 2, 0);
  const int kmax = engine.nearestIndex(T);
  for (int kf = 0; kf <= last; ++kf) {
    tab->first_of_kf[std::size_t(kf)] = int(pairs.size());
    if (kf > kmax) continue;
    const double t_lo = std::max(0.0, (kf - 0.5) * delta);
    const double t_hi = kf == last ? T : std::min(T, (kf + 0.5) * delta);
    for (int kb = engine.nearestIndex(T - t_hi); kb <= engine.nearestIndex(T - t_lo); ++kb) {
      pairs.push_back({kf, kb, 0.0, 0.0});
    }
  }
  tab->first_of_kf[std::size_t(last) + 1] = int(pairs.size());
  const std::vector<Proposal> props = proposalsOf(*source.cache, pairs, parallel);
  tab->pairs.resize(pairs.size());
  Packer packer(lib);
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    packer.add(props[p], pairs[p].i, pairs[p].j, tab->pairs[p]);
  }
  packer.finish(tab->storage);
  return tab;
}

std::shared_ptr<const ProposalTable> buildUniformTable(const ProposalSource& source, double T) {
  const PackedLibrary& lib = *source.lib;
  const UniformPairTable engine(*source.cache, T);
  auto tab = std::make_shared<ProposalTable>();
  tab->T = T;
  const std::vector<GridPair>& pairs = engine.pairs();
  tab->pairs.resize(pairs.size());
  Packer packer(lib);
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    packer.add(engine.proposal(int(p)), pairs[p].i, pairs[p].j, tab->pairs[p]);
    tab->t_mid.push_back(0.5 * (pairs[p].t_begin + pairs[p].t_end));
  }
  packer.finish(tab->storage);
  tab->cumulative = engine.cumulative();
  packCoverage(lib, *tab);
  return tab;
}

void uniformGuardReached(const SamplerParams& p, double T) {
  tie::uniformGuardReached(T, p.max_candidates, p.source->cache->kind());
}

const PackedProposal& proposalOutsideTable(const ProposalSource& source, int kf, int kb) {
  thread_local PackedProposal prop;
  thread_local AlignedVector<double> storage;
  Packer packer(*source.lib);
  packer.add(source.cache->get(kf, kb), kf, kb, prop);
  packer.finish(storage);
  return prop;
}

}  // namespace tie::kernels::detail
