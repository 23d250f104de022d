# The embeddable runtime: header-only C++17, standard library only.
# Works as a subdirectory of ftcsynth and as a standalone project (cmake -S runtime), so that it
# can be installed on its own: cmake -S runtime -B b && cmake --install b --prefix <p>; consumers
# then use find_package(ftc_runtime) and link ftc::runtime (see runtime/examples/hover_fault).
# The runtime's version for a standalone build; as a subdirectory it must be the top-level
# project's version (the one version, project() in the top-level CMakeLists.txt).
set(ftc_runtime_version 0.1.0)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.20)
  project(ftc_runtime VERSION ${ftc_runtime_version} LANGUAGES CXX)
elseif(NOT ftc_runtime_version VERSION_EQUAL PROJECT_VERSION)
  message(FATAL_ERROR "runtime/CMakeLists.txt: ftc_runtime_version ${ftc_runtime_version} is not "
                      "the project's version ${PROJECT_VERSION}: set it to ${PROJECT_VERSION}")
endif()

# The flags of an embedded target, the one list for every strict build of runtime code: the
# runtime tests, the header compile tests of generated/, the runtime benchmark and (through the
# installed ftc_runtimeConfig.cmake) the example consumer. No exceptions, no RTTI, every warning
# an error.
set(FTC_RUNTIME_STRICT_FLAGS -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Werror -Wshadow
    -Wdouble-promotion -Wconversion -Wno-sign-conversion)
if(NOT CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(FTC_RUNTIME_STRICT_FLAGS ${FTC_RUNTIME_STRICT_FLAGS} PARENT_SCOPE)
endif()

add_library(ftc_runtime INTERFACE)
add_library(ftc::runtime ALIAS ftc_runtime)
set_target_properties(ftc_runtime PROPERTIES EXPORT_NAME runtime)
target_include_directories(ftc_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(ftc_runtime INTERFACE cxx_std_17)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(FTC_RUNTIME_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ftc_runtime)
install(TARGETS ftc_runtime EXPORT ftc_runtimeTargets COMPONENT ftc_runtime)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT ftc_runtime
        FILES_MATCHING PATTERN "*.h")
install(EXPORT ftc_runtimeTargets NAMESPACE ftc:: DESTINATION ${FTC_RUNTIME_CMAKE_DIR}
        COMPONENT ftc_runtime)
list(JOIN FTC_RUNTIME_STRICT_FLAGS " " FTC_RUNTIME_STRICT_FLAGS_TEXT)
configure_package_config_file(cmake/ftc_runtimeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ftc_runtimeConfig.cmake INSTALL_DESTINATION ${FTC_RUNTIME_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ftc_runtimeConfigVersion.cmake
  VERSION ${ftc_runtime_version} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ftc_runtimeConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ftc_runtimeConfigVersion.cmake
        DESTINATION ${FTC_RUNTIME_CMAKE_DIR} COMPONENT ftc_runtime)
