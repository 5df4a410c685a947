# the tests that decode a video or read a still back are an executable of their own (VIDEO)
set(APP_VIDEO_TESTS faults_test.cpp render_compare_test.cpp render_faults_test.cpp run_command_test.cpp)
battswarm_test_dir(app_tests battswarm_app NEEDS_BINARY EXCEPT ${APP_VIDEO_TESTS})
battswarm_test_dir(app_video_tests battswarm_app NEEDS_BINARY VIDEO ONLY ${APP_VIDEO_TESTS})
