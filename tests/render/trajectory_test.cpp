// trajectory.bin: round trip within quantisation, stride, truncated and corrupt files, and every
// field checked (counts against the bytes left, numbers finite and in range, times increasing,
// agreement with the run's config).
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>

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
  // compact: 26 bytes per robot, 13 per resource, 52 per record, a 36-byte end record
  const size_t per = 52 + 17 * 26 + in[0].resources.size() * 13;
  EXPECT_EQ(fs::file_size(f), 8 + 4 + 4 + 8 + 2 + 8 + per * in.size() + 36);
  TrajectoryReader again(f);
  EXPECT_EQ(again.end().samples, 6);
  EXPECT_EQ(again.end().last_tick, 50);
  EXPECT_EQ(again.end().last_time_s, 2.5);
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

// The message of the TrajectoryError reading `f` throws (one line, starting with the file), or
// "" when the whole file reads.
std::string error_of(const fs::path& f, const RunConfig* cfg = nullptr) {
  try {
    if (cfg) {
      TrajectoryReader r(f, *cfg);
      Snapshot s;
      while (r.next(s)) {
      }
    } else {
      read_trajectory(f);
    }
  } catch (const TrajectoryError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(f.string() + ": ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg;
  }
  return "";
}

TEST(Trajectory, AFileCutAnywhereIsAnErrorAtOpenNamingTheRecord) {
  RunConfig cfg;
  cfg.swarm.size = 17;
  const fs::path f = write(tmp_file("trunc.bin"), cfg, samples(cfg, 3));
  const std::string whole = [&] { std::ifstream in(f, std::ios::binary); return std::string(std::istreambuf_iterator<char>(in), {}); }();
  const size_t header = 8 + 4 + 4 + 8 + 2 + 8, record = (whole.size() - header - 36) / 3;
  struct Cut {
    size_t size;
    std::string says;
  };
  const Cut cuts[] = {
      {whole.size() - 36, "record 3 at byte " + std::to_string(header + 3 * record) +
                              ": no end record: the file ends after 3 whole records (cut short"},  // at a record boundary
      {header + record, "record 1 at byte " + std::to_string(header + record) + ": no end record: the file ends after 1 whole records"},
      {whole.size() - 1, "record 3 at byte " + std::to_string(header + 3 * record) + ": truncated end record (got 35 of 36 bytes"},
      {whole.size() - 100, "record 2 at byte " + std::to_string(header + 2 * record) + ": truncated record (expected "},
      {header + 5, "record 0 at byte " + std::to_string(header) + ": truncated record header (got 5 of 8 bytes"},
      {header, "record 0 at byte " + std::to_string(header) + ": no end record: the file ends after 0 whole records"},
      {30, "header at byte 24: bad method name length (got 8, expected 1 to 4, the bytes left in the file)"},
      {20, "truncated header (got 20 bytes, expected at least 26)"}};
  for (const Cut& c : cuts) {
    SCOPED_TRACE(c.size);
    std::ofstream(f, std::ios::binary | std::ios::trunc) << whole.substr(0, c.size);
    try {
      TrajectoryReader r(f);  // fails at once: nothing is rendered from a file cut short
      ADD_FAILURE() << "opened a file cut to " << c.size << " bytes";
    } catch (const TrajectoryError& e) {
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    }
  }
}

// Every cut of a whole file, at each of its bytes, fails at open with one line; every byte
// inverted (the records' checksums made right again, so that the field checks must catch it)
// either fails with one line or reads the same number of samples.
TEST(Trajectory, EveryCutAndEveryByteChangedIsCaughtOrHarmless) {
  RunConfig cfg;
  cfg.swarm.size = 3;
  cfg.render.stride_s = 0.5;
  std::vector<Snapshot> v = samples(cfg, 3);
  for (Snapshot& s : v) {
    s.robots.resize(3);
    s.resources.resize(2);
    s.resources_collected = 0;
    s.robots_alive = int(std::count_if(s.robots.begin(), s.robots.end(), [](auto& r) { return r.state != RobotState::Lost; }));
  }
  const fs::path f = write(tmp_file("every.bin"), cfg, v);
  const std::string whole = [&] { std::ifstream in(f, std::ios::binary); return std::string(std::istreambuf_iterator<char>(in), {}); }();
  const fs::path g = tmp_file("every_cut.bin");
  for (size_t cut = 0; cut < whole.size(); ++cut) {
    std::ofstream(g, std::ios::binary | std::ios::trunc) << whole.substr(0, cut);
    EXPECT_NE(error_of(g), "") << "a file cut to " << cut << " of " << whole.size() << " bytes read as whole";
  }
  // the records' places, to fix their checksums after a change
  std::vector<size_t> records;
  for (size_t at = 34; whole.compare(at, 4, "SNAP") == 0;) {
    records.push_back(at);
    uint32_t payload;
    std::memcpy(&payload, whole.data() + at + 4, 4);
    at += 12 + payload;
  }
  ASSERT_EQ(records.size(), 3u);
  int caught = 0;
  for (size_t at = 0; at < whole.size(); ++at)
    for (const unsigned char x : {0xff}) {
      std::string b = whole;
      b[at] = char(uint8_t(b[at]) ^ x);
      for (size_t r : records) {
        uint32_t payload;
        std::memcpy(&payload, b.data() + r + 4, 4);
        if (r + 12 + payload > b.size()) continue;  // the size itself was changed
        uint32_t h = 2166136261u;
        for (size_t i = 0; i < payload; ++i) h = (h ^ uint8_t(b[r + 8 + i])) * 16777619u;
        std::memcpy(b.data() + r + 8 + payload, &h, 4);
      }
      std::ofstream(g, std::ios::binary | std::ios::trunc) << b;
      const std::string e = error_of(g);
      if (!e.empty()) {
        ++caught;
        continue;
      }
      EXPECT_EQ(read_trajectory(g).size(), 3u) << "byte " << at << " ^ " << int(x);
    }
  // the rest no check can see: low mantissa bytes, batteries, EU (any value is a valid one)
  EXPECT_GT(caught, int(whole.size()) / 3);
}

// A record's 4-byte payload size claiming far more than the file holds is refused before any
// allocation (the 58-byte file that claimed 260 MB).
TEST(Trajectory, SizesAreCheckedAgainstTheBytesLeftBeforeAllocating) {
  RunConfig cfg;
  cfg.swarm.size = 17;
  const fs::path f = write(tmp_file("claims.bin"), cfg, samples(cfg, 2));
  std::string bytes = [&] { std::ifstream in(f, std::ios::binary); return std::string(std::istreambuf_iterator<char>(in), {}); }();
  const size_t header = 8 + 4 + 4 + 8 + 2 + 8;
  const auto patch32 = [&](size_t at, uint32_t v) { std::memcpy(bytes.data() + at, &v, 4); };
  patch32(header + 4, 260'000'000);
  std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
  EXPECT_NE(error_of(f).find("record 0 at byte 34: implausible record size (got 260000000 bytes, expected 40 to "),
            std::string::npos);
  // a plausible size that runs into the end record
  patch32(header + 4, 3000);
  std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
  EXPECT_NE(error_of(f).find("truncated record (expected"), std::string::npos);
  // the header's method length beyond the file, and a swarm size no config allows
  std::string h = bytes.substr(0, 58);
  h[24] = char(0xff);
  h[25] = char(0xff);
  std::ofstream(f, std::ios::binary | std::ios::trunc) << h;
  EXPECT_NE(error_of(f).find("header at byte 24: bad method name length (got 65535, expected 1 to 32"), std::string::npos);
  h = bytes;
  const uint32_t absurd = 4'000'000'000u;
  std::memcpy(h.data() + 12, &absurd, 4);
  std::ofstream(f, std::ios::binary | std::ios::trunc) << h;
  EXPECT_NE(error_of(f).find("header at byte 12: implausible swarm size (got 4000000000, expected 1 to 100000)"),
            std::string::npos);
}

// Writes records made by `edit` from good samples, with correct checksums: only the field
// checks can catch them.
fs::path with_records(const std::string& name, const RunConfig& cfg, int n,
                      const std::function<void(std::vector<Snapshot>&)>& edit) {
  std::vector<Snapshot> v = samples(cfg, n);
  edit(v);
  return write(tmp_file(name), cfg, v);
}

TEST(Trajectory, EveryFieldIsChecked) {
  RunConfig cfg;
  cfg.swarm.size = 17;
  cfg.physics.control_hz = 20;  // samples() puts ticks 10 apart, 0.5 s apart
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* name;
    std::function<void(std::vector<Snapshot>&)> edit;
    std::string says;
  };
  const Case cases[] = {
      {"nan_time", [&](auto& v) { v[1].time_s = nan; }, "record 1 at byte "},
      {"nan_time_says", [&](auto& v) { v[1].time_s = nan; }, ": bad time (got nan, expected a finite time >= 0 s)"},
      {"time_backwards", [&](auto& v) { v[2].time_s = 0.2; }, "record 2 at byte "},
      {"time_backwards_says", [&](auto& v) { v[2].time_s = 0.2; },
       ": time does not increase (got 0.2 s, expected > 0.5 s, the time of the record before)"},
      {"tick_backwards", [&](auto& v) { v[2].tick = 10; }, ": tick does not increase (got 10, expected > 10"},
      {"nan_position", [&](auto& v) { v[1].robots[3].position.y() = nan; }, ": robot 3: position outside the arena (got ("},
      {"far_resource", [&](auto& v) { v[0].resources[1].position.x() = 5000; }, ": resource 1: position outside the arena"},
      {"nan_energy", [&](auto& v) { v[1].energy_used = nan; }, ": energy used is not finite and increasing (got nan"},
      {"energy_backwards", [&](auto& v) { v[2].energy_used = 0; }, ": energy used is not finite and increasing (got 0"},
      {"alive_wrong", [&](auto& v) { v[0].robots_alive = 99; }, ": robots alive does not match the robots' states (got 99"},
      {"collected_down", [&](auto& v) { v[0].resources_collected = 5; }, "record 1 at byte "},
      {"negative_tick", [&](auto& v) { v[0].tick = -3; }, "record 0 at byte 34: negative tick (got -3"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path f = with_records(std::string(c.name) + ".bin", cfg, 3, [&](std::vector<Snapshot>& v) {
      for (Snapshot& s : v) s.robots_alive = 17 - int(std::count_if(s.robots.begin(), s.robots.end(), [](auto& r) {
                                                          return r.state == RobotState::Lost;
                                                        }));
      for (Snapshot& s : v) s.resources_collected = 0;
      c.edit(v);
    });
    EXPECT_NE(error_of(f).find(c.says), std::string::npos);
  }
  // a bad state and bad flag bytes, patched in (the writer cannot produce them)
  const fs::path f = with_records("state.bin", cfg, 1, [](auto& v) {
    v[0].robots_alive = int(std::count_if(v[0].robots.begin(), v[0].robots.end(), [](auto& r) { return r.state != RobotState::Lost; }));
  });
  std::string bytes = [&] { std::ifstream in(f, std::ios::binary); return std::string(std::istreambuf_iterator<char>(in), {}); }();
  const size_t robot0 = 34 + 8 + 40;  // record 0's first robot
  const auto rewrite = [&](size_t at, char value) {
    std::string b = bytes;
    b[at] = value;
    // the checksum covers the payload: recompute it so that only the field check can fail
    uint32_t payload;
    std::memcpy(&payload, b.data() + 34 + 4, 4);
    uint32_t h = 2166136261u;
    for (size_t i = 0; i < payload; ++i) h = (h ^ uint8_t(b[34 + 8 + i])) * 16777619u;
    std::memcpy(b.data() + 34 + 8 + payload, &h, 4);
    std::ofstream(f, std::ios::binary | std::ios::trunc) << b;
  };
  rewrite(robot0 + 20, 9);
  EXPECT_NE(error_of(f).find("record 0 at byte 34: robot 0: unknown robot state (got 9, expected 0 to 6)"), std::string::npos);
  rewrite(robot0 + 21, 2);
  EXPECT_NE(error_of(f).find("record 0 at byte 34: robot 0: unknown flags (got 2, expected 0 or 1)"), std::string::npos);
  rewrite(robot0 + 12, 0);  // qw's low byte
  rewrite(robot0 + 13, char(0x80));  // qw negative
  EXPECT_NE(error_of(f).find("robot 0: not a unit quaternion"), std::string::npos);
}

TEST(Trajectory, TheRecordsMustAgreeWithTheRunsConfig) {
  RunConfig cfg;
  cfg.method = "liu";
  cfg.swarm.size = 17;
  cfg.physics.control_hz = 20;  // ticks 10 apart, 0.5 s apart
  cfg.arena.size_x = cfg.arena.size_y = 12;
  cfg.resources.on_field = 25;  // and up to 17 carried
  const fs::path f = with_records("agree.bin", cfg, 3, [](auto& v) {
    for (Snapshot& s : v) {
      s.resources_collected = 0;
      s.robots_alive = int(std::count_if(s.robots.begin(), s.robots.end(), [](auto& r) { return r.state != RobotState::Lost; }));
    }
  });
  EXPECT_EQ(error_of(f), "");
  EXPECT_EQ(error_of(f, &cfg), "");
  struct Case {
    const char* name;
    std::function<void(RunConfig&)> edit;
    std::string says;
  };
  const Case cases[] = {
      {"size", [](RunConfig& c) { c.swarm.size = 8; },
       "header at byte 12: swarm size 17 does not match the config (got swarm.size 8, expected 17"},
      {"method", [](RunConfig& c) { c.method = "null"; },
       "header at byte 26: method \"liu\" does not match the config (got method null, expected liu"},
      {"rate", [](RunConfig& c) { c.physics.control_hz = 5; }, "record 1 at byte "},
      {"rate_says", [](RunConfig& c) { c.physics.control_hz = 5; },
       ": time does not match the tick (got 0.5 s at tick 10, expected 2 s at the config's 5 Hz)"},
      {"limit", [](RunConfig& c) { c.stop.time_limit_s = 0.5; }, "record 2 at byte "},
      {"limit_says", [](RunConfig& c) { c.stop.time_limit_s = 0.5; }, ": time after the end of the run (got 1 s"},
      {"arena", [](RunConfig& c) { c.arena.size_x = 1; }, ": position outside the arena (got ("},
      {"resources", [](RunConfig& c) { c.resources.on_field = 2; },
       "record 0 at byte 29: implausible record size (got 859 bytes, expected 40 to 729 for 17 robots and at most 19 resources)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    RunConfig other = cfg;
    c.edit(other);
    EXPECT_NE(error_of(f, &other).find(c.says), std::string::npos) << error_of(f, &other);
  }
}

TEST(Trajectory, VersionOneFilesAreRefusedWithAReason) {
  RunConfig cfg;
  cfg.swarm.size = 17;
  const fs::path f = write(tmp_file("v1.bin"), cfg, samples(cfg, 1));
  std::string bytes = [&] { std::ifstream in(f, std::ios::binary); return std::string(std::istreambuf_iterator<char>(in), {}); }();
  bytes[8] = 1;
  std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
  EXPECT_NE(error_of(f).find("header at byte 8: format version 1, written by an older battswarm without an end record"),
            std::string::npos);
}

}  // namespace
}  // namespace battswarm
