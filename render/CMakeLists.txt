# render: world snapshot -> scene description -> OSMesa GL -> pixels -> PNG / MP4.
# FFmpeg's libraries directly for H.264: OpenCV's writer cannot pass x264 its CRF.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(battswarm_render STATIC ${RENDER_SOURCES})
target_link_libraries(battswarm_render PUBLIC battswarm_sim PkgConfig::OSMESA PkgConfig::CAIRO PkgConfig::LIBAV opencv_core opencv_imgproc)
target_include_directories(battswarm_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
