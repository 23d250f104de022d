# The embeddable runtime: header-only C++17, standard library only.
# Works as a subdirectory of ftcsynth and as a standalone project (cmake -S runtime), so that it
# can be installed on its own: cmake -S runtime -B b && cmake --install b --prefix <p>; consumers
# then use find_package(ftc_runtime) and link ftc::runtime (see runtime/examples/hover_fault).
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.20)
  project(ftc_runtime VERSION 0.1.0 LANGUAGES CXX)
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
configure_package_config_file(cmake/ftc_runtimeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ftc_runtimeConfig.cmake INSTALL_DESTINATION ${FTC_RUNTIME_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ftc_runtimeConfigVersion.cmake
  VERSION 0.1.0 COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ftc_runtimeConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ftc_runtimeConfigVersion.cmake
        DESTINATION ${FTC_RUNTIME_CMAKE_DIR} COMPONENT ftc_runtime)
