# rehabsim_dsl: scenario language (lexer, parser, checker) -> engine/model descriptions.
# Links rehabsim_model only: no Simbody here.
file(GLOB_RECURSE DSL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rehabsim_dsl STATIC ${DSL_SOURCES})
target_include_directories(rehabsim_dsl PUBLIC ${REHABSIM_ROOT})
target_link_libraries(rehabsim_dsl PUBLIC rehabsim_model)
