# render: world snapshot -> scene description -> OSMesa GL -> pixels -> PNG / MP4.
# FFmpeg's libraries directly for H.264: OpenCV's writer cannot pass x264 its CRF.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
# The media module (render/media_module.h): the code that needs OSMesa and FFmpeg's libraries, in
# a shared object of its own that the program loads on first use, so that no other start of it
# loads those ~120 shared libraries. Hidden symbols but its one entry.
set(MEDIA_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gl_osmesa.cpp ${CMAKE_CURRENT_SOURCE_DIR}/av_encoder.cpp
                  ${CMAKE_CURRENT_SOURCE_DIR}/media_entry.cpp)
add_library(battswarm_media MODULE ${MEDIA_SOURCES})
target_link_libraries(battswarm_media PRIVATE battswarm_flags PkgConfig::OSMESA PkgConfig::LIBAV opencv_core opencv_imgproc
                      Eigen3::Eigen)
target_include_directories(battswarm_media SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(battswarm_media PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# self-contained: every symbol it uses comes from the libraries it names (none from the program)
target_link_options(battswarm_media PRIVATE -Wl,--no-undefined)
install(TARGETS battswarm_media LIBRARY DESTINATION lib/battswarm)
# the module and the program must come from one build: a random id, fixed for this build tree
if(NOT BATTSWARM_MEDIA_BUILD_ID)
  string(RANDOM LENGTH 16 _id)
  set(BATTSWARM_MEDIA_BUILD_ID ${_id} CACHE INTERNAL "pairs the program with its media module")
endif()
target_compile_definitions(battswarm_media PRIVATE BATTSWARM_MEDIA_BUILD_ID="${BATTSWARM_MEDIA_BUILD_ID}")

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM RENDER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gl_osmesa.cpp ${CMAKE_CURRENT_SOURCE_DIR}/av_encoder.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/media_entry.cpp)
add_library(battswarm_render STATIC ${RENDER_SOURCES})
target_link_libraries(battswarm_render PUBLIC battswarm_sim PkgConfig::CAIRO opencv_core opencv_imgproc ${CMAKE_DL_LIBS})
target_include_directories(battswarm_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(battswarm_render PRIVATE BATTSWARM_MEDIA_BUILD_ID="${BATTSWARM_MEDIA_BUILD_ID}"
                           BATTSWARM_MEDIA_BUILD_PATH="$<TARGET_FILE:battswarm_media>")
# whatever links render can load the module: build it with them
add_dependencies(battswarm_render battswarm_media)
