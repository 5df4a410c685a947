# Google Benchmark suites; run them with scripts/bench.sh, which writes JSON under bench-results/.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(SRC ${BENCH_SOURCES})
  get_filename_component(NAME ${SRC} NAME_WE)
  add_executable(${NAME} ${SRC})
  target_link_libraries(${NAME} PRIVATE battswarm_app ${OpenCV_LIBS} benchmark::benchmark benchmark::benchmark_main)
endforeach()
