# A pure-DEM binary carries no beam, coupling or spring code: counts the pipedem::beam::,
# pipedem::coupling:: and pipedem::soil:: symbols (nm -C) in BINARY, which must be none, and in
# CONTROL, a coupled example, which must be some (so that the check can fail).
# cmake -DBINARY=... -DCONTROL=... -P check_symbols.cmake
function(count_symbols file out)
  execute_process(COMMAND nm -C "${file}" OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm failed on ${file}")
  endif()
  string(REGEX MATCHALL "pipedem::(beam|coupling|soil)::[^\n]*" found "${symbols}")
  list(LENGTH found n)
  set(${out} ${n} PARENT_SCOPE)
endfunction()
count_symbols("${BINARY}" in_binary)
count_symbols("${CONTROL}" in_control)
message(STATUS "beam/coupling/spring symbols: ${in_binary} in ${BINARY}, ${in_control} in ${CONTROL}")
if(NOT in_binary EQUAL 0)
  message(FATAL_ERROR "the pure-DEM binary carries ${in_binary} beam/coupling/spring symbols")
endif()
if(in_control EQUAL 0)
  message(FATAL_ERROR "the control binary carries none: the check would pass anything")
endif()
