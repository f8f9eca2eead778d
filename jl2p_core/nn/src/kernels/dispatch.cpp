#include <Eigen/Core>
#include <atomic>
#include <cstdlib>
#include <mutex>

#include "jl2p/nn/kernels.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"

// One Eigen ABI across the program: every translation unit that sees Eigen under its own name is
// built with Ceres's settings (Debian's libceres is built for generic x86-64: 16-byte alignment,
// malloc already aligned), which the top-level CMakeLists.txt sets for all of them.
static_assert(EIGEN_MAX_ALIGN_BYTES == 16 && EIGEN_DEFAULT_ALIGN_BYTES == 16 &&
                  EIGEN_MALLOC_ALREADY_ALIGNED == 1,
              "Eigen's alignment must be Ceres's (16 bytes, malloc already aligned): built with "
              "other -march or EIGEN_* flags than the top-level CMakeLists.txt sets?");

namespace jl2p::nn::kernels {
namespace {

constexpr const char* kVariable = "JL2P_KERNELS";

std::atomic<const KernelSet*> g_active{nullptr};
std::mutex g_choose;
const char* g_how = "chosen from the CPU";  // guarded by g_choose

const KernelSet* find_built(std::string_view name) {
  for (const KernelSet* set : built_sets()) {
    if (name == set->name) return set;
  }
  return nullptr;
}

std::string names_of(const std::vector<const KernelSet*>& sets) {
  std::vector<std::string> names;
  for (const KernelSet* set : sets) names.emplace_back(set->name);
  return join(names, ", ");
}

// The set called `name`, checked: InputError naming `where` when it is unknown or unavailable.
const KernelSet& checked_set(std::string_view name, const std::string& where) {
  const KernelSet* set = find_built(name);
  if (name != "generic" && name != "avx2" && name != "avx512") {
    throw InputError(where, "'" + std::string(name) +
                                "' is not a kernel set (expected generic, avx2 or avx512)");
  }
  if (set == nullptr) {
    throw InputError(where, "this build has no '" + std::string(name) +
                                "' kernels (it has: " + names_of(built_sets()) + ")");
  }
  if (!cpu_runs(*set)) {
    throw InputError(where, "this CPU cannot run the '" + std::string(name) + "' kernels (" +
                                set->instructions + "); it runs: " + names_of(runnable_sets()));
  }
  return *set;
}

}  // namespace

std::vector<const KernelSet*> built_sets() {
#if defined(JL2P_KERNELS_X86)
  return {&generic_kernel_set(), &avx2_kernel_set(), &avx512_kernel_set()};
#else
  return {&generic_kernel_set()};
#endif
}

std::vector<const KernelSet*> runnable_sets() {
  std::vector<const KernelSet*> sets;
  for (const KernelSet* set : built_sets()) {
    if (cpu_runs(*set)) sets.push_back(set);
  }
  return sets;
}

bool cpu_runs(const KernelSet& set) {
#if defined(JL2P_KERNELS_X86)
  // The x86-64 micro-architecture levels each set is built for (-march=x86-64-vN); GCC's test
  // also asks the OS (XGETBV) whether it saves the AVX registers.
  if (&set == &avx512_kernel_set()) return __builtin_cpu_supports("x86-64-v4") != 0;
  if (&set == &avx2_kernel_set()) return __builtin_cpu_supports("x86-64-v3") != 0;
  return __builtin_cpu_supports("x86-64-v2") != 0;
#else
  return &set == &generic_kernel_set();
#endif
}

const KernelSet& active() {
  if (const KernelSet* set = g_active.load(std::memory_order_acquire)) return *set;
  std::lock_guard<std::mutex> lock(g_choose);
  if (const KernelSet* set = g_active.load(std::memory_order_relaxed)) return *set;
  const KernelSet* chosen = nullptr;
  if (const char* forced = std::getenv(kVariable); forced != nullptr && *forced != '\0') {
    chosen = &checked_set(forced, kVariable);
    g_how = "forced by JL2P_KERNELS";
  } else {
    const std::vector<const KernelSet*> sets = runnable_sets();
    if (sets.empty()) {
      throw RuntimeError("this CPU lacks the instructions jl2p is built for (" +
                         std::string(generic_kernel_set().instructions) + ")");
    }
    chosen = sets.back();
  }
  g_active.store(chosen, std::memory_order_release);
  return *chosen;
}

void select(std::string_view name) {
  const KernelSet& set = checked_set(name, "kernel set");
  std::lock_guard<std::mutex> lock(g_choose);
  g_how = "selected by the program";
  g_active.store(&set, std::memory_order_release);
}

ScopedSelection::ScopedSelection(std::string_view name) : previous_(&active()) {
  {
    std::lock_guard<std::mutex> lock(g_choose);
    previous_how_ = g_how;
  }
  select(name);
}

ScopedSelection::~ScopedSelection() {
  std::lock_guard<std::mutex> lock(g_choose);
  g_how = previous_how_;
  g_active.store(previous_, std::memory_order_release);
}

std::string describe_active() {
  const KernelSet& set = active();
  std::lock_guard<std::mutex> lock(g_choose);
  std::string text = std::string(set.name) + " (" + set.instructions + "), ";
  text += g_how;
  text += "; this CPU runs: " + names_of(runnable_sets());
  return text;
}

}  // namespace jl2p::nn::kernels
