# A consumer project: uses only the installed runtime and one generated airframe header.
#   cmake -S runtime/examples/hover_fault -B b -DCMAKE_PREFIX_PATH=<runtime prefix> \
#         -DFTC_AIRFRAME_HEADER=<path>/paper_hexa.hpp -DFTC_AIRFRAME_NAMESPACE=ftc_generated::paper_hexa
cmake_minimum_required(VERSION 3.20)
project(ftc_hover_fault_example LANGUAGES CXX)

find_package(ftc_runtime 0.1 REQUIRED CONFIG)

set(FTC_AIRFRAME_HEADER "" CACHE FILEPATH "generated airframe header (codegen output)")
set(FTC_AIRFRAME_NAMESPACE "" CACHE STRING "namespace of the generated Airframe struct")
if(NOT EXISTS "${FTC_AIRFRAME_HEADER}" OR FTC_AIRFRAME_NAMESPACE STREQUAL "")
  message(FATAL_ERROR "set FTC_AIRFRAME_HEADER (an existing file) and FTC_AIRFRAME_NAMESPACE")
endif()

add_executable(hover_fault main.cc)
target_link_libraries(hover_fault PRIVATE ftc::runtime)
target_compile_definitions(hover_fault PRIVATE
  FTC_AIRFRAME_HEADER="${FTC_AIRFRAME_HEADER}" FTC_AIRFRAME_NAMESPACE=${FTC_AIRFRAME_NAMESPACE})
# Built as the runtime is tested: FTC_RUNTIME_STRICT_FLAGS comes with find_package(ftc_runtime).
target_compile_options(hover_fault PRIVATE ${FTC_RUNTIME_STRICT_FLAGS})
