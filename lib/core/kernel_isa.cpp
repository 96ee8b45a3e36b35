#include "core/kernel_isa.hpp"

#include <cstdlib>
#include <string>

#include "core/error.hpp"

namespace sf {

namespace {

KernelIsa cpu_isa()
{
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl"))
    return KernelIsa::Avx512;
  return __builtin_cpu_supports("avx2") ? KernelIsa::Avx2 : KernelIsa::Portable;
}

// The CPU's level, lowered to SPHEROFIBER_KERNELS when that is set (never raised above the CPU's).
KernelIsa chosen_isa()
{
  const KernelIsa cpu = cpu_isa();
  const char *forced = std::getenv("SPHEROFIBER_KERNELS");
  if (!forced) return cpu;
  const std::string name = forced;
  if (name == "portable") return KernelIsa::Portable;
  if (name == "avx2") return cpu == KernelIsa::Portable ? cpu : KernelIsa::Avx2;
  throw InputError("SPHEROFIBER_KERNELS = '" + name + "': expected 'portable' or 'avx2' (or unset: the best the CPU has)");
}

} // namespace

KernelIsa kernel_isa()
{
  static const KernelIsa isa = chosen_isa();
  return isa;
}

const char *kernel_isa_name(KernelIsa isa)
{
  return isa == KernelIsa::Avx512 ? "avx512" : isa == KernelIsa::Avx2 ? "avx2" : "portable";
}

} // namespace sf
