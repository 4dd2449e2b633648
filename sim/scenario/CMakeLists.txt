# sim/scenario: YAML schema, defaults, validation, matrix, seeded randomisation. It links the
# built-in stack for the registry of built-in components that names are checked against.
# scenarios/grocery.yaml is compiled in (builtinGroceryYaml): the build turns it into a C++ array
# and regenerates that source whenever the YAML file changes.
set(grocery_yaml ${PROJECT_SOURCE_DIR}/scenarios/grocery.yaml)
set(grocery_cpp ${CMAKE_CURRENT_BINARY_DIR}/builtin_grocery.cpp)
add_custom_command(
  OUTPUT ${grocery_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${grocery_yaml} -DOUTPUT=${grocery_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${grocery_yaml} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "Embedding scenarios/grocery.yaml"
  VERBATIM)

# One fields_<section>.cpp per schema section.
file(GLOB field_tables CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fields_*.cpp)
ab_module(scenario
  SOURCES yaml_reader.cpp ${field_tables}
          value_aliases.cpp walk.cpp validate.cpp shelf_slots.cpp episode_setup.cpp digest.cpp load.cpp
          key_reference.cpp key_meanings.cpp scenario_name.cpp
          ${grocery_cpp}
  DEPS ab_robot ab_stack ab_rng ab_geom yaml-cpp)
