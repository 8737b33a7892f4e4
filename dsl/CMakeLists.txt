# rehabsim_dsl: scenario language (lexer, parser, checker) -> engine/model descriptions.
# Links rehabsim_model only: no Simbody here.
file(GLOB_RECURSE DSL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# scenarios/default.rehab is built into the program as a C++ raw string;
# configure_file re-runs whenever the scenario changes.
set(REHABSIM_DEFAULT_SCENARIO_FILE ${REHABSIM_ROOT}/scenarios/default.rehab)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${REHABSIM_DEFAULT_SCENARIO_FILE})
file(READ ${REHABSIM_DEFAULT_SCENARIO_FILE} REHABSIM_DEFAULT_SCENARIO)
string(FIND "${REHABSIM_DEFAULT_SCENARIO}" ")rehab_default\"" REHABSIM_DEFAULT_DELIMITER)
if(NOT REHABSIM_DEFAULT_DELIMITER EQUAL -1)
  message(FATAL_ERROR "scenarios/default.rehab must not contain the raw-string delimiter )rehab_default\"")
endif()
set(REHABSIM_EMBEDDED_DEFAULT_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_default.cpp)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/embedded_default.cpp.in ${REHABSIM_EMBEDDED_DEFAULT_CPP} @ONLY)

add_library(rehabsim_dsl STATIC ${DSL_SOURCES} ${REHABSIM_EMBEDDED_DEFAULT_CPP})
rehabsim_include_interface(rehabsim_dsl PUBLIC dsl)  # sees dsl/ and, through rehabsim_model, engine/model
target_link_libraries(rehabsim_dsl PUBLIC rehabsim_model)
