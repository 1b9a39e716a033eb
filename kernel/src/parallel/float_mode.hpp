// Subnormal numbers (magnitude below 2.2e-308) flushed to zero, for the
// kernel's parallel stages (Executor::run).
//
// Why: in a settled bed some spins decay geometrically towards zero under
// the contact damping, until they are subnormal. On x86 every operation on a
// subnormal then takes a microcode assist of ~100 cycles or more, and one
// such particle slows a whole vector of lanes (the sphere drift and the
// contact law run eight particles or contacts at a time). In the sphere
// benchmark bed, 15 spin components of 7,200 were subnormal after settling
// and the drift took 50 % longer. No DEM quantity in SI units means
// anything at 1e-308, so it is zero instead (FTZ and DAZ on x86, FZ on
// AArch64; elsewhere nothing changes).
//
// Scoped: the thread's floating-point mode is restored on exit, so a program
// that embeds the kernel keeps its own.
#pragma once

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace ovoid {

class SubnormalsFlushed {
 public:
  SubnormalsFlushed() {
#if defined(__SSE2__)
    saved_ = _mm_getcsr();
    _mm_setcsr(saved_ | kFlushToZero | kDenormalsAreZero);
#elif defined(__aarch64__)
    __asm__ volatile("mrs %0, fpcr" : "=r"(saved_));
    __asm__ volatile("msr fpcr, %0" : : "r"(saved_ | kFlushToZero));
#endif
  }
  ~SubnormalsFlushed() {
#if defined(__SSE2__)
    _mm_setcsr(saved_);
#elif defined(__aarch64__)
    __asm__ volatile("msr fpcr, %0" : : "r"(saved_));
#endif
  }
  SubnormalsFlushed(const SubnormalsFlushed&) = delete;
  SubnormalsFlushed& operator=(const SubnormalsFlushed&) = delete;

 private:
#if defined(__SSE2__)
  static constexpr unsigned kFlushToZero = 0x8000, kDenormalsAreZero = 0x0040;  // MXCSR bits 15 and 6
  unsigned saved_ = 0;
#elif defined(__aarch64__)
  static constexpr unsigned long kFlushToZero = 1ul << 24;  // FPCR.FZ
  unsigned long saved_ = 0;
#endif
};

}  // namespace ovoid
