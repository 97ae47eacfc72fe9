# config: the one configuration layer (docs/configuration.md): the YAML reader (file, line,
# `extends` and `--set` attribution, duplicate keys), field declarations (YAML key, member, unit,
# range), the check helper of every ValidateOrThrow() and the structured ConfigError.
# Depends on yaml-cpp and Eigen only; robots, sim and tracker link it.
add_library(config STATIC
  check.cpp
  config_error.cpp
  field.cpp
  range.cpp
  yaml_fields.cpp
  yaml_reader.cpp
)
target_include_directories(config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(config PUBLIC Eigen3::Eigen yaml-cpp)
armsight_warnings(config)
