#pragma once
// RSPH_VECTOR_CLONES on a function with a vectorisable loop makes the default (portable) build
// carry two versions of it: one for any x86-64 (SSE2, two doubles per instruction) and one for
// x86-64-v3 (AVX2, four), chosen once at load time from the CPU (GCC target_clones, an ifunc).
// Contraction stays off (-ffp-contract=off) and every vectorised operation is correctly rounded,
// so both versions give bitwise the same numbers (bench/compare_builds.sh against a build with
// RSPH_CLONES=OFF and against the native build, docs/performance.md).
// With RSPH_NATIVE the whole build already targets the build machine: no clones. With
// RSPH_CLONES=OFF (RSPH_NO_CLONES) only the portable version is built, so that a machine with
// AVX2 can run and check the path that older CPUs take (bench/compare_builds.sh).
#if defined(RSPH_NATIVE_BUILD) || defined(RSPH_NO_CLONES) || !defined(__x86_64__) || !defined(__GNUC__) || defined(__clang__)
#define RSPH_VECTOR_CLONES
#else
#define RSPH_VECTOR_CLONES gnu::target_clones("arch=x86-64-v3", "default")
#endif
