# Google Benchmark suites; run them with scripts/bench.sh, which writes JSON under bench-results/.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(SRC ${BENCH_SOURCES})
  get_filename_component(NAME ${SRC} NAME_WE)
  add_executable(${NAME} ${SRC})
  target_link_libraries(${NAME} PRIVATE battswarm_app ${OpenCV_LIBS} benchmark::benchmark benchmark::benchmark_main)
  # render_bench records its runs from configs/paper.yaml
  target_compile_definitions(${NAME} PRIVATE BATTSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
