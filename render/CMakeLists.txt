# rehabsim_render: off-screen frames (OSMesa), plots (cairo), reports, from recorded runs.
file(GLOB_RECURSE RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(RENDER_SOURCES)
  add_library(rehabsim_render STATIC ${RENDER_SOURCES})
  target_include_directories(rehabsim_render PUBLIC ${REHABSIM_ROOT})
  target_link_libraries(rehabsim_render PUBLIC rehabsim_io PkgConfig::OSMESA PkgConfig::CAIRO PNG::PNG)
endif()
