# rehabsim_model: plain C++ descriptions (subject, exoskeleton, load, ...).
# No Simbody and no file format, so dsl/ can produce them.
file(GLOB_RECURSE MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp)
add_library(rehabsim_model STATIC ${MODEL_SOURCES})
target_include_directories(rehabsim_model PUBLIC ${REHABSIM_ROOT})

# rehabsim_engine: PAM physics, Simbody plant, controllers, reference, simulation, metrics.
file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/pam/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plant/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/control/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/metrics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tuning/*.cpp)
add_library(rehabsim_engine STATIC ${ENGINE_SOURCES})
target_include_directories(rehabsim_engine PUBLIC ${REHABSIM_ROOT})
target_include_directories(rehabsim_engine SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_link_libraries(rehabsim_engine PUBLIC rehabsim_model ${Simbody_LIBRARIES} Eigen3::Eigen PkgConfig::IPOPT)
