// trajectory.bin: round trip within quantisation, stride, truncated and corrupt files.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "render/demo_scene.h"
#include "sim/trajectory.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

fs::path tmp_file(const std::string& name) {
  const fs::path d = fs::current_path() / "render_test_out" / "trajectory";
  fs::create_directories(d);
  return d / name;
}

std::vector<Snapshot> samples(const RunConfig& cfg, int n) {
  std::vector<Snapshot> v;
  for (int k = 0; k < n; ++k) {
    Snapshot s = demo_snapshot(cfg, 17, uint64_t(k + 1));
    s.tick = 10 * k;
    s.time_s = 0.5 * k;
    s.energy_used = 0.1234567 * k;
    // a tilted robot (full fidelity) and a negative-w quaternion survive the trip
    s.robots[2].orientation = Eigen::Quaterniond(-0.5, 0.5, -0.5, 0.5);
    s.robots[4].orientation = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized());
    v.push_back(s);
  }
  return v;
}

fs::path write(const fs::path& f, const RunConfig& cfg, const std::vector<Snapshot>& v) {
  TrajectoryWriter w(f, cfg);
  for (const Snapshot& s : v) w.add(s);
  w.close();
  return f;
}

TEST(Trajectory, RoundTripWithinQuantisation) {
  RunConfig cfg;
  cfg.method = "liu+null";
  cfg.swarm.size = 17;
  const std::vector<Snapshot> in = samples(cfg, 6);
  const fs::path f = write(tmp_file("round.bin"), cfg, in);
  TrajectoryReader reader(f);
  EXPECT_EQ(reader.header().robots, 17u);
  EXPECT_EQ(reader.header().stride_s, cfg.render.stride_s);
  EXPECT_EQ(reader.header().method, "liu+null");
  const std::vector<Snapshot> out = read_trajectory(f);
  ASSERT_EQ(out.size(), in.size());
  for (size_t k = 0; k < in.size(); ++k) {
    const Snapshot &a = in[k], &b = out[k];
    EXPECT_EQ(a.tick, b.tick);
    EXPECT_EQ(a.time_s, b.time_s);
    EXPECT_EQ(a.resources_collected, b.resources_collected);
    EXPECT_EQ(a.robots_alive, b.robots_alive);
    EXPECT_EQ(a.energy_used, b.energy_used);
    EXPECT_EQ(b.method, "liu+null");
    ASSERT_EQ(a.robots.size(), b.robots.size());
    for (size_t i = 0; i < a.robots.size(); ++i) {
      const RobotSnapshot &r = a.robots[i], &q = b.robots[i];
      EXPECT_LT((r.position - q.position).norm(), 1e-5);  // float32
      EXPECT_LT(r.orientation.angularDistance(q.orientation), 2e-4);  // int16 quaternion
      EXPECT_EQ(r.state, q.state);
      EXPECT_EQ(r.carrying, q.carrying);
      EXPECT_NEAR(r.battery, q.battery, 0.5 / 65535 + 1e-12);  // uint16
      EXPECT_NEAR(r.EU, q.EU, 0.5 / 65535 + 1e-12);
    }
    ASSERT_EQ(a.resources.size(), b.resources.size());
    for (size_t i = 0; i < a.resources.size(); ++i) {
      EXPECT_LT((a.resources[i].position - b.resources[i].position).norm(), 1e-5);
      EXPECT_EQ(a.resources[i].carried, b.resources[i].carried);
    }
  }
  // compact: 26 bytes per robot, 13 per resource, 52 per record
  const size_t per = 52 + 17 * 26 + in[0].resources.size() * 13;
  EXPECT_EQ(fs::file_size(f), 8 + 4 + 4 + 8 + 2 + 8 + per * in.size());
}

TEST(Trajectory, DueOncePerStride) {
  RunConfig cfg;
  cfg.render.stride_s = 0.5;
  TrajectoryWriter w(tmp_file("due.bin"), cfg);
  Snapshot s;
  std::vector<double> at;
  for (int tick = 0; tick <= 25; ++tick) {
    s.time_s = tick * 0.2;
    if (w.due(s.time_s)) {
      w.add(s);
      at.push_back(s.time_s);
    }
  }
  const std::vector<double> expect = {0.0, 0.6, 1.0, 1.6, 2.0, 2.6, 3.0, 3.6, 4.0, 4.6, 5.0};
  ASSERT_EQ(at.size(), expect.size());
  for (size_t k = 0; k < at.size(); ++k) EXPECT_NEAR(at[k], expect[k], 1e-9);
  EXPECT_EQ(w.samples(), int64_t(expect.size()));
}

TEST(Trajectory, TruncatedFileIsAnErrorNamingTheFile) {
  RunConfig cfg;
  cfg.swarm.size = 17;
  const fs::path f = write(tmp_file("trunc.bin"), cfg, samples(cfg, 3));
  const auto size = fs::file_size(f);
  for (uintmax_t cut : {size - 1, size - 100, uintmax_t(30)}) {
    fs::resize_file(f, cut);
    try {
      read_trajectory(f);
      FAIL() << "no error for a file cut to " << cut << " bytes";
    } catch (const TrajectoryError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(f.string()), std::string::npos) << msg;
      EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  }
  // the records before the cut are still readable one by one
  const fs::path g = write(tmp_file("trunc2.bin"), cfg, samples(cfg, 3));
  fs::resize_file(g, fs::file_size(g) - 5);
  TrajectoryReader r(g);
  Snapshot s;
  EXPECT_TRUE(r.next(s));
  EXPECT_TRUE(r.next(s));
  EXPECT_THROW(r.next(s), TrajectoryError);
}

TEST(Trajectory, CorruptAndForeignFilesAreErrors) {
  RunConfig cfg;
  cfg.swarm.size = 17;
  const fs::path f = write(tmp_file("corrupt.bin"), cfg, samples(cfg, 2));
  {
    std::fstream io(f, std::ios::in | std::ios::out | std::ios::binary);
    io.seekg(200);
    const int c = io.get();
    io.seekp(200);
    io.put(char(c ^ 0xff));
  }
  EXPECT_THROW(read_trajectory(f), TrajectoryError);
  const fs::path g = tmp_file("foreign.bin");
  std::ofstream(g) << "tick,time_s\n0,0\n";
  try {
    read_trajectory(g);
    FAIL();
  } catch (const TrajectoryError& e) {
    EXPECT_NE(std::string(e.what()).find("not a battswarm trajectory"), std::string::npos);
  }
  EXPECT_THROW(read_trajectory(tmp_file("missing.bin")), TrajectoryError);
}

}  // namespace
}  // namespace battswarm
