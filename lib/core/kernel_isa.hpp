#pragma once
// Which instruction set the element kernels run on: the best the CPU has of AVX-512 (F, DQ and
// VL), AVX2 and portable x86-64 (SSE2). Every level gives the same numbers lane by lane (the same
// IEEE operations, no FMA) and sums in an order that does not depend on the vector width
// (energy/lane_sum.hpp, solve/fire_passes.hpp). The fan-area kernel, the fused fiber pass and
// FIRE's vector passes have AVX-512 variants; the other kernels run their AVX2 code there.
// SPHEROFIBER_KERNELS=portable or =avx2 forces a lower level (tests,
// comparisons); any other value is an input error, raised at the programs' start
// (core/app_main.hpp).
namespace sf {

enum class KernelIsa { Portable, Avx2, Avx512 };

KernelIsa kernel_isa(); // decided once per process; throws InputError for a bad SPHEROFIBER_KERNELS
const char *kernel_isa_name(KernelIsa isa);
inline bool avx2_kernels() { return kernel_isa() != KernelIsa::Portable; } // the AVX2 code runs on both upper levels

} // namespace sf
