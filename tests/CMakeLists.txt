# One test binary per concern (tests/<concern>/*.cpp, compiled as one unity source), doctest's main once.
find_package(doctest CONFIG REQUIRED)

option(PIPEDEM_SANITIZE "Unit tests only, without the slow suite (for the sanitizer pass)" OFF)

add_library(pipedem_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(pipedem_doctest_main PUBLIC doctest::doctest)
target_compile_features(pipedem_doctest_main PUBLIC cxx_std_20)

function(pipedem_add_test concern)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${concern}/*.cpp)
  add_executable(test_${concern} ${sources} $<TARGET_OBJECTS:pipedem_doctest_main>)
  target_link_libraries(test_${concern} PRIVATE pipedem::pipedem doctest::doctest pipedem_warnings)
  set_target_properties(test_${concern} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  if(PIPEDEM_SANITIZE)
    add_test(NAME ${concern} COMMAND test_${concern} --test-suite-exclude=slow)
  else()
    add_test(NAME ${concern} COMMAND test_${concern})
  endif()
  set_tests_properties(${concern} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")
endfunction()

foreach(concern core contact integrate search walls dem beam ground soil coupling static io)
  pipedem_add_test(${concern})
endforeach()
# the soil's same bits for any thread count, built with FMA (not in the sanitizer pass: one more
# binary to build there, and the sanitizers test memory, not rounding)
if(PIPEDEM_FMA_FLAGS AND NOT PIPEDEM_SANITIZE)
  pipedem_add_test(fma)
  target_compile_options(test_fma PRIVATE ${PIPEDEM_FMA_FLAGS})
endif()
# the AFL++ corpus and crashing inputs that test_io replays (scripts/fuzz.sh adds to them)
target_compile_definitions(test_io PRIVATE PIPEDEM_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")

if(PIPEDEM_CONSUMER_TESTS AND NOT PIPEDEM_SANITIZE)
  add_test(NAME consumer_find_package
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_fp
            -DMODE=find_package -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  add_test(NAME consumer_add_subdirectory
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_as
            -DMODE=add_subdirectory -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
endif()
