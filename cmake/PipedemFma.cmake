# PIPEDEM_FMA_FLAGS: the -march that gives AVX2 and FMA (x86-64-v3) when the compiler takes it and
# this machine runs it, else empty. For test_fma (the same bits for any thread count when the
# compiler fuses products into sums) and the FMA build of the settle benchmark only: the project's
# other programs stay generic x86-64, so their results are those of any x86-64 machine.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
check_cxx_source_runs([=[
int main() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? 0 : 1;
}
]=] PIPEDEM_CPU_RUNS_X86_64_V3)
unset(CMAKE_REQUIRED_FLAGS)
if(PIPEDEM_CPU_RUNS_X86_64_V3)
  set(PIPEDEM_FMA_FLAGS -march=x86-64-v3)
else()
  set(PIPEDEM_FMA_FLAGS "")
  message(STATUS "pipedem: this machine or compiler has no x86-64-v3; test_fma and settle_peer_fma are left out")
endif()
