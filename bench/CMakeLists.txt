# Benchmarks: Google Benchmark microbenchmarks and the peers' settle scene.
find_package(benchmark CONFIG REQUIRED)

add_executable(bench_contact_search contact_search.cpp)
target_link_libraries(bench_contact_search PRIVATE pipedem::pipedem benchmark::benchmark pipedem_warnings)

add_executable(bench_pipe_contact_search pipe_contact_search.cpp)
target_link_libraries(bench_pipe_contact_search PRIVATE pipedem::pipedem benchmark::benchmark pipedem_warnings)

add_executable(settle_peer settle_peer.cpp)
target_link_libraries(settle_peer PRIVATE pipedem::pipedem pipedem_warnings)
# the same scene built for x86-64-v3 (AVX2 and FMA), as a user who compiles for their machine
if(PIPEDEM_FMA_FLAGS)
  add_executable(settle_peer_fma settle_peer.cpp)
  target_link_libraries(settle_peer_fma PRIVATE pipedem::pipedem pipedem_warnings)
  target_compile_options(settle_peer_fma PRIVATE ${PIPEDEM_FMA_FLAGS})
endif()

add_executable(bench_leave_out leave_out.cpp)
target_link_libraries(bench_leave_out PRIVATE pipedem::pipedem benchmark::benchmark pipedem_warnings)

add_executable(bench_beam_newmark beam_newmark.cpp)
target_link_libraries(bench_beam_newmark PRIVATE pipedem::pipedem benchmark::benchmark pipedem_warnings)

# error against run time for the cases with closed forms (docs/accuracy.md); a plain program
add_executable(bench_accuracy accuracy.cpp)
target_link_libraries(bench_accuracy PRIVATE pipedem::pipedem pipedem_warnings)

# what the energy balance error of an impact comes from (docs/dem.md); a plain program
add_executable(bench_energy_sources energy_sources.cpp)
target_link_libraries(bench_energy_sources PRIVATE pipedem::pipedem pipedem_warnings)
