#include "core/kernel_isa.hpp"

#include <cstdlib>
#include <cstring>

namespace sf {

KernelIsa kernel_isa()
{
  static const KernelIsa isa = [] {
    const char *forced = std::getenv("SPHEROFIBER_KERNELS");
    if (forced && std::strcmp(forced, "portable") == 0) return KernelIsa::Portable;
    return __builtin_cpu_supports("avx2") ? KernelIsa::Avx2 : KernelIsa::Portable;
  }();
  return isa;
}

const char *kernel_isa_name(KernelIsa isa) { return isa == KernelIsa::Avx2 ? "avx2" : "portable"; }

} // namespace sf
