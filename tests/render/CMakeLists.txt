battswarm_test_dir(render_tests battswarm_render EXCEPT gl_test.cpp)
battswarm_test_dir(render_gl_tests battswarm_render VIDEO ONLY gl_test.cpp)
