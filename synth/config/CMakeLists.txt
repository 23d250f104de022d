# Loaders of user files (requirements, design configurations, gains) into plain data.
add_library(ftc_config
  requirements_file.cc
  design_config.cc
  gains_file.cc
)
add_library(ftc::config ALIAS ftc_config)
target_include_directories(ftc_config PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_config PUBLIC cxx_std_20)
target_link_libraries(ftc_config PUBLIC ftc::goals ftc::control ftc::multicopter ftc::io
                      PRIVATE ftc_warnings)

# The airframe section reader (airframe_file.h): its own library, so that codegen tools need
# neither the goals nor the tuner; ftc_config links it for LoadDesignConfig.
add_library(ftc_airframe_file airframe_file.cc)
add_library(ftc::airframe_file ALIAS ftc_airframe_file)
target_include_directories(ftc_airframe_file PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_airframe_file PUBLIC cxx_std_20)
target_link_libraries(ftc_airframe_file PUBLIC ftc::airframe ftc::io PRIVATE ftc_warnings)
target_link_libraries(ftc_config PUBLIC ftc::airframe_file)
