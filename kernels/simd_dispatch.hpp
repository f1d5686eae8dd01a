#pragma once
// Run-time SIMD dispatch (Google Highway, third_party_notes/highway.md). Each kernels/simd_*.cpp
// compiles its kernels once per x86-64 target (SSSE3, SSE4, AVX2, AVX-512, and SCALAR for CPUs
// without SSSE3: Highway 1.0.3 has no SSE2 target) and picks the best one the CPU supports on
// first call, so the default build runs on any x86-64 without -march flags. Highway is included
// only in those translation units and in simd_dispatch.cpp; public headers are plain.
#include <string>
#include <vector>

namespace ritstar::kernels {

// The largest dimension the batch kernels (kernels/simd_*.hpp) take: the planners' own limit.
// A kernel called with a larger d writes nothing.
constexpr int kMaxBatchDim = 32;

// The instruction set the dispatched kernels run with on this CPU (for example "AVX3" for
// AVX-512, "AVX2"), recorded in every result's metadata.
std::string simd_target_name();

// Every target compiled into this binary that this CPU supports, best first.
std::vector<std::string> simd_compiled_targets();

// Makes the dispatched kernels use the named target (one of simd_compiled_targets()) until the
// next call; an empty name restores the CPU's best. For tests and benchmarks, so that one
// machine exercises and measures every code path (AVX2 and SSE4 on an AVX-512 CPU). Not thread
// safe: call it while no kernel runs. Any other name restores the best and returns false.
bool simd_select_target_for_testing(const std::string& name);

}  // namespace ritstar::kernels
