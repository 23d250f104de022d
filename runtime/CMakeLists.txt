# The embeddable runtime: header-only C++17, standard library only.
add_library(ftc_runtime INTERFACE)
add_library(ftc::runtime ALIAS ftc_runtime)
target_include_directories(ftc_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(ftc_runtime INTERFACE cxx_std_17)
