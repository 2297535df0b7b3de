// Which compiled kernel runs: the vector ISA (one table of entry points per ISA, kernel_table.hpp,
// chosen once from TIE_ISA or the CPU) and the dimension (fixed_dimensions.hpp). Baseline code,
// like everything outside the ISA regions.
#include <atomic>
#include <cstdlib>
#include <mutex>
#include <string>

#include "fixed_dimensions.hpp"
#include "kernel_table.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/kernels/isa.hpp"

// Each ISA's table, defined in its ISA region (isa_table.cpp); TIE_KERNELS_CARRY_<ISA> says which
// this build compiled (kernels/CMakeLists.txt).
#if TIE_KERNELS_CARRY_AVX512
namespace tie::kernels::detail::avx512 {
extern const KernelTable kTable;
}
#endif
#if TIE_KERNELS_CARRY_AVX2
namespace tie::kernels::detail::avx2 {
extern const KernelTable kTable;
}
#endif
namespace tie::kernels::detail::baseline {
extern const KernelTable kTable;
}

namespace tie::kernels {

namespace {

struct Isa {
  std::string_view name;
  const detail::KernelTable* table;
  bool (*supported)();
};

#if defined(__x86_64__) || defined(__i386__)
bool cpuHas(bool avx512) {
  __builtin_cpu_init();  // may run before libgcc's own constructor did
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                    __builtin_cpu_supports("bmi") && __builtin_cpu_supports("popcnt");
  if (!avx512) return avx2;
  return avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
}
#endif

// Best first: the order of the automatic choice. The CPU checks cover every extension that
// isa_begin.hpp's target pragma of the ISA enables.
const Isa kIsas[] = {
#if TIE_KERNELS_CARRY_AVX512
    {"avx512", &detail::avx512::kTable, [] { return cpuHas(true); }},
#endif
#if TIE_KERNELS_CARRY_AVX2
    {"avx2", &detail::avx2::kTable, [] { return cpuHas(false); }},
#endif
    {"baseline", &detail::baseline::kTable, [] { return true; }},
};

constexpr std::string_view kNames[] = {
#if TIE_KERNELS_CARRY_AVX512
    "avx512",
#endif
#if TIE_KERNELS_CARRY_AVX2
    "avx2",
#endif
    "baseline",
};

// "a, b or c" (last: " or "), or "a, b, c" (last: ", ").
std::string nameList(std::span<const std::string_view> names, const char* last = " or ") {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    s += i == 0 ? "" : i + 1 == names.size() ? last : ", ";
    s += names[i];
  }
  return s;
}

// The table of `name`, or InputError saying why not (`what`: where the name came from).
const detail::KernelTable& tableOf(std::string_view name, const std::string& what) {
  for (const Isa& isa : kIsas) {
    if (isa.name != name) continue;
    if (!isa.supported()) {
      throw InputError(what + ": this CPU does not support " + std::string(name) +
                       " (it supports " + nameList(supportedIsas(), ", ") + ")");
    }
    return *isa.table;
  }
  const bool known = name == "avx512" || name == "avx2" || name == "baseline";
  throw InputError(what + ": " +
                   (known ? "this binary does not carry " + std::string(name) + " kernels"
                          : "unknown ISA '" + std::string(name) + "'") +
                   " (expected " + nameList(compiledIsas()) + ")");
}

std::atomic<const detail::KernelTable*> active{nullptr};
std::mutex choice_mutex;

const detail::KernelTable& choose() {
  const std::lock_guard lock(choice_mutex);
  if (const detail::KernelTable* chosen = active.load(std::memory_order_acquire)) return *chosen;
  const detail::KernelTable* table = nullptr;
  if (const char* env = std::getenv("TIE_ISA"); env && *env) {
    table = &tableOf(env, "TIE_ISA=" + std::string(env));
  } else {
    for (const Isa& isa : kIsas) {
      if (isa.supported()) {
        table = isa.table;
        break;
      }
    }
  }
  active.store(table, std::memory_order_release);
  return *table;
}

std::atomic<bool> fixed_dimensions{true};

}  // namespace

std::string_view activeIsa() {
  return detail::activeKernels().isa;
}

std::span<const std::string_view> compiledIsas() {
  return kNames;
}

std::vector<std::string_view> supportedIsas() {
  std::vector<std::string_view> names;
  for (const Isa& isa : kIsas) {
    if (isa.supported()) names.push_back(isa.name);
  }
  return names;
}

void forceIsa(std::string_view isa) {
  const detail::KernelTable& table = tableOf(isa, "ISA '" + std::string(isa) + "'");
  const std::lock_guard lock(choice_mutex);
  active.store(&table, std::memory_order_release);
}

std::string isaDescription() {
  return std::string(activeIsa()) + " (carries " + nameList(compiledIsas(), ", ") + ")";
}

namespace detail {

const KernelTable& activeKernels() {
  const KernelTable* table = active.load(std::memory_order_acquire);
  return table ? *table : choose();
}

void useFixedDimensions(bool on) {
  fixed_dimensions.store(on, std::memory_order_relaxed);
}

int dispatchedDimension(const PackedLibrary& lib) {
  const int n = lib.dimension();
  // The dynamic path needs rows padded to a multiple of 8, so n = 2 and 4 always stay fixed.
  const bool fixed = n == 2 || n == 4 || fixed_dimensions.load(std::memory_order_relaxed);
#define TIE_FIXED_DIMENSION(N) \
  if (fixed && n == N) return N;
  TIE_FOR_EACH_FIXED_DIMENSION(TIE_FIXED_DIMENSION)
#undef TIE_FIXED_DIMENSION
  return 0;
}

}  // namespace detail

}  // namespace tie::kernels
