#pragma once
// Run-time SIMD dispatch (Google Highway, third_party_notes/highway.md). Each kernels/simd_*.cpp
// compiles its kernels once per x86-64 target (SSE2 ... AVX-512) and picks the best one the CPU
// supports on first call, so the default build runs on any x86-64 without -march flags. Highway
// is included only in those translation units and in simd_dispatch.cpp; public headers are plain.
#include <string>
#include <vector>

namespace ritstar::kernels {

// The largest dimension the batch kernels (kernels/simd_*.hpp) take: the planners' own limit.
// A kernel called with a larger d writes nothing.
constexpr int kMaxBatchDim = 32;

// The instruction set the dispatched kernels run with on this CPU (for example "AVX3" for
// AVX-512, "AVX2"), recorded in every result's metadata.
std::string simd_target_name();

// Every target compiled into this binary, best first.
std::vector<std::string> simd_compiled_targets();

}  // namespace ritstar::kernels
