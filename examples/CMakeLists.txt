# One folder per example; each also runs as a short test at a tiny size.
add_executable(settle settle/main.cpp)
target_link_libraries(settle PRIVATE pipedem::pipedem pipedem_warnings)
set_target_properties(settle PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/settle)
add_test(NAME example_settle COMMAND settle --n 4 --steps 400 --out ${CMAKE_CURRENT_BINARY_DIR}/settle/test_out)
