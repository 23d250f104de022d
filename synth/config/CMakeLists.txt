# Loaders of user files (requirements, design configurations, gains) into plain data.
ftc_add_library(config
  requirements_file.cc
  design_config.cc
  gains_file.cc
)
target_link_libraries(ftc_config PUBLIC ftc::goals ftc::control ftc::multicopter ftc::io)

# The airframe section reader (airframe_file.h): its own library, so that codegen tools need
# neither the goals nor the tuner; ftc_config links it for LoadDesignConfig.
ftc_add_library(airframe_file airframe_file.cc)
target_link_libraries(ftc_airframe_file PUBLIC ftc::airframe ftc::io)
target_link_libraries(ftc_config PUBLIC ftc::airframe_file)
