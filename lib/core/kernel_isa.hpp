#pragma once
// Which instruction set the element kernels run on: the best the CPU has of AVX-512 (F, DQ and
// VL), AVX2 and portable x86-64 (SSE2). Every level gives the same numbers lane by lane (the same
// IEEE operations, no FMA): gradients bit for bit, energies summed in vector lanes to a few ulps.
// Only the fan-area kernel has an AVX-512 variant (eight polygons per vector, bit-identical to the
// four-lane one); every other kernel runs its AVX2 code there, so AVX2 and AVX-512 machines give
// the same energies too. SPHEROFIBER_KERNELS=portable or =avx2 forces a lower level (tests,
// comparisons); any other value is an input error, raised at the programs' start
// (core/app_main.hpp).
namespace sf {

enum class KernelIsa { Portable, Avx2, Avx512 };

KernelIsa kernel_isa(); // decided once per process; throws InputError for a bad SPHEROFIBER_KERNELS
const char *kernel_isa_name(KernelIsa isa);
inline bool avx2_kernels() { return kernel_isa() != KernelIsa::Portable; } // the AVX2 code runs on both upper levels

} // namespace sf
