# Runtime tests. Built strictly, as an embedded target would be: no exceptions, no RTTI, every
# warning an error (GoogleTest detects -fno-exceptions and sets GTEST_HAS_EXCEPTIONS=0 itself).
set(FTC_RT_STRICT_FLAGS -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Werror -Wshadow
    -Wdouble-promotion -Wconversion -Wno-sign-conversion)

function(ftc_runtime_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ftc::runtime GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                             ${PROJECT_SOURCE_DIR}/runtime/examples/hover_fault)
  target_compile_options(${name} PRIVATE ${FTC_RT_STRICT_FLAGS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS runtime)
endfunction()

ftc_runtime_test(runtime_test
  gain_schedule_test.cc ftc_law_test.cc allocation_test.cc lve_test.cc mrac_test.cc
  fdd_speed_test.cc tskf_test.cc controller_test.cc)
# Separate program: it replaces the global operator new to count allocations.
ftc_runtime_test(runtime_zero_alloc_test zero_alloc_test.cc)

# Out-of-tree consumer: configure and install the runtime alone into a temporary prefix, build
# runtime/examples/hover_fault against it with one airframe header, run it.
add_test(NAME runtime_install_example
  COMMAND ${CMAKE_COMMAND}
    -DRUNTIME_SOURCE_DIR=${PROJECT_SOURCE_DIR}/runtime
    -DEXAMPLE_SOURCE_DIR=${PROJECT_SOURCE_DIR}/runtime/examples/hover_fault
    -DAIRFRAME_HEADER=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/paper_hexa.hpp
    -DAIRFRAME_NAMESPACE=ftc_generated::paper_hexa
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_example
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_example_test.cmake)
set_tests_properties(runtime_install_example PROPERTIES TIMEOUT 600 LABELS runtime)
