battswarm_test_dir(render_tests battswarm_render NEEDS_BINARY EXCEPT gl_test.cpp)
battswarm_test_dir(render_gl_tests battswarm_render VIDEO ONLY gl_test.cpp)
# media_module_test.cpp: a stand-in module from another build
add_library(test_other_build_media MODULE other_build_media.cpp)
target_link_libraries(test_other_build_media PRIVATE battswarm_flags opencv_core Eigen3::Eigen)
target_include_directories(test_other_build_media SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(test_other_build_media PROPERTIES CXX_VISIBILITY_PRESET hidden)
target_compile_definitions(render_tests PRIVATE TEST_OTHER_BUILD_MEDIA="$<TARGET_FILE:test_other_build_media>"
                           BATTSWARM_MEDIA_BUILD_ID="${BATTSWARM_MEDIA_BUILD_ID}")
add_dependencies(render_tests test_other_build_media)
