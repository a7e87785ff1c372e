#pragma once
// The hand-written controllers of the calibration table that the benchmarks time and compare
// designs with, as --fsm-config strings.
namespace sms::bench {

struct HandWritten {
  const char* label;
  const char* fsm;
};

inline constexpr HandWritten kHandWritten[] = {
    {"explore", "--nstates 1 --s0 0 --rwm0 50"},
    {"explore-stop-on-black", "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1"},
    {"phototaxis", "--nstates 1 --s0 2"},
    {"attraction-3", "--nstates 1 --s0 4 --att0 3"},
    {"repulsion-3", "--nstates 1 --s0 5 --rep0 3"},
    {"stop-explore-neighbours",
     "--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 4 --p0x0 3 --w0x0 5 --s1 0 --rwm1 20 --n1 1 --n1x0 0 --c1x0 3 --p1x0 2 --w1x0 10"},
};

}  // namespace sms::bench
