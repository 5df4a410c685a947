# sim: config structs, the ODE world, sensors, controllers, the tick and run recordings.
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/methods/*.cpp)
add_library(battswarm_sim STATIC ${SIM_SOURCES})
add_dependencies(battswarm_sim battswarm_version)
target_link_libraries(battswarm_sim PUBLIC battswarm_flags PkgConfig::ODE Eigen3::Eigen yaml-cpp ${CMAKE_DL_LIBS})
