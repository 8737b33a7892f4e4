# One GoogleTest executable per folder of tests/ (mirroring the sources);
# every *_test.cpp in the folder is part of it. REHABSIM_SOURCE_DIR lets tests
# find scenarios and data files.
include(GoogleTest)

set(REHABSIM_TEST_LIBRARIES rehabsim_engine rehabsim_dsl rehabsim_io)
if(TARGET rehabsim_render)
  list(APPEND REHABSIM_TEST_LIBRARIES rehabsim_render)
endif()
if(TARGET rehabsim_app_lib)
  list(APPEND REHABSIM_TEST_LIBRARIES rehabsim_app_lib)
endif()

file(GLOB TEST_FOLDERS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder ${TEST_FOLDERS})
  if(IS_DIRECTORY ${folder})
    get_filename_component(area ${folder} NAME)
    file(GLOB_RECURSE area_sources CONFIGURE_DEPENDS ${folder}/*_test.cpp)
    if(area_sources)
      set(target rehabsim_${area}_tests)
      add_executable(${target} ${area_sources})
      target_link_libraries(${target} PRIVATE ${REHABSIM_TEST_LIBRARIES} GTest::gtest GTest::gtest_main Threads::Threads)
      target_compile_definitions(${target} PRIVATE
        REHABSIM_SOURCE_DIR="${REHABSIM_ROOT}"
        REHABSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
      gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
    endif()
  endif()
endforeach()

# Extra ctest entries (shell-level tests, fuzz runs) live in CMake files named
# tests/<area>/tests.cmake.
file(GLOB EXTRA_TEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
foreach(extra ${EXTRA_TEST_FILES})
  include(${extra})
endforeach()
