# Benchmarks (Google Benchmark). Every bench/*_bench.cpp is its own binary.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE rehabsim_app_lib benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE REHABSIM_SOURCE_DIR="${REHABSIM_ROOT}")
endforeach()
