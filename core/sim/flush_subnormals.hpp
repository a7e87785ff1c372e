#pragma once
// A scope in which floating-point operations flush subnormal results and inputs to zero
// (x86's FTZ and DAZ modes), restoring the thread's previous mode when it ends. On other
// processors it does nothing.
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace sms::sim {

class FlushSubnormals {
 public:
#if defined(__SSE__)
  FlushSubnormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | kFlushToZero | kSubnormalsAreZero); }
  ~FlushSubnormals() { _mm_setcsr(saved_); }
#else
  FlushSubnormals() = default;
#endif
  FlushSubnormals(const FlushSubnormals&) = delete;
  FlushSubnormals& operator=(const FlushSubnormals&) = delete;

 private:
#if defined(__SSE__)
  static constexpr unsigned kFlushToZero = 0x8000;
  static constexpr unsigned kSubnormalsAreZero = 0x0040;
  unsigned saved_;
#endif
};

}  // namespace sms::sim
