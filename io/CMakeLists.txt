# rehabsim_io: data files in and out (CSV, OpenSim .mot/.sto, JSON).
file(GLOB_RECURSE IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rehabsim_io STATIC ${IO_SOURCES})
target_include_directories(rehabsim_io PUBLIC ${REHABSIM_ROOT})
target_link_libraries(rehabsim_io PUBLIC rehabsim_model nlohmann_json::nlohmann_json)
