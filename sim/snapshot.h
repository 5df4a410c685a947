// A plain, physics-free picture of the world at one tick: what recorders, the trajectory file
// and the renderer read. Built by World::snapshot(); never holds ODE handles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/robot_state.h"

namespace battswarm {

struct RobotSnapshot {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, chassis centre
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  RobotState state = RobotState::Searching;
  double battery = 0.0;  // fraction of a full battery
  double EU = 1.0;       // current upper threshold (charge target)
  bool carrying = false;
};

struct ResourceSnapshot {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, cube centre
  bool carried = false;
};

struct Snapshot {
  int64_t tick = 0;
  double time_s = 0.0;
  int resources_collected = 0;
  int robots_alive = 0;
  double energy_used = 0.0;  // battery fractions used by the swarm so far
  std::string method;
  std::vector<RobotSnapshot> robots;        // index = robot id
  std::vector<ResourceSnapshot> resources;  // resources on the field or carried
};

}  // namespace battswarm
