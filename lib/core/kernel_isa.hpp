#pragma once
// Which instruction set the element kernels run on: AVX2 where the CPU has it, else portable
// x86-64 (SSE2). Both give bit-identical numbers (the same IEEE operations lane by lane, no FMA);
// SPHEROFIBER_KERNELS=portable forces the portable path (tests, machines without AVX2).
namespace sf {

enum class KernelIsa { Portable, Avx2 };

KernelIsa kernel_isa(); // decided once per process
const char *kernel_isa_name(KernelIsa isa);

} // namespace sf
