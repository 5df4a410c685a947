// trajectory.bin writer and reader. Little-endian fields, packed, no padding; one FNV-1a
// checksum per record so that a corrupt file is an error rather than a wrong video.
#include "sim/trajectory.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace battswarm {
namespace {

static_assert(std::endian::native == std::endian::little, "trajectory.bin is little-endian");

constexpr char kMagic[8] = {'B', 'S', 'W', 'T', 'R', 'A', 'J', '\0'};
constexpr uint32_t kRecordMagic = 0x50414E53;  // "SNAP"
constexpr size_t kRecordFixed = 8 + 8 + 4 + 4 + 8 + 4 + 4;  // tick .. n_resources
constexpr size_t kRobotBytes = 12 + 8 + 1 + 1 + 2 + 2;
constexpr size_t kResourceBytes = 12 + 1;
constexpr uint32_t kMaxCount = 10'000'000;  // sanity bound on robots / resources per record

uint32_t fnv1a(const unsigned char* p, size_t n) {
  uint32_t h = 2166136261u;
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 16777619u;
  return h;
}

template <class T> void put(std::vector<unsigned char>& b, T v) {
  const size_t at = b.size();
  b.resize(at + sizeof(T));
  std::memcpy(b.data() + at, &v, sizeof(T));
}
template <class T> T get(const unsigned char*& p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  p += sizeof(T);
  return v;
}

uint16_t quantise_unit(double f) {
  return uint16_t(std::lround(std::clamp(f, 0.0, 1.0) * 65535.0));
}
int16_t quantise_q(double c) { return int16_t(std::lround(std::clamp(c, -1.0, 1.0) * 32767.0)); }

std::string where(const std::filesystem::path& f) { return f.string() + ": "; }

}  // namespace

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& file, const RunConfig& cfg)
    : file_(file), stride_s_(cfg.render.stride_s) {
  out_.open(file, std::ios::binary | std::ios::trunc);
  if (!out_) throw TrajectoryError(where(file) + "cannot create trajectory file");
  std::vector<unsigned char> h(kMagic, kMagic + 8);
  put<uint32_t>(h, kTrajectoryVersion);
  put<uint32_t>(h, uint32_t(cfg.swarm.size));
  put<double>(h, stride_s_);
  put<uint16_t>(h, uint16_t(std::min<size_t>(cfg.method.size(), 65535)));
  h.insert(h.end(), cfg.method.begin(), cfg.method.begin() + std::min<size_t>(cfg.method.size(), 65535));
  out_.write(reinterpret_cast<const char*>(h.data()), std::streamsize(h.size()));
  if (!out_) throw TrajectoryError(where(file) + "cannot write trajectory header");
}

TrajectoryWriter::~TrajectoryWriter() {
  if (out_.is_open()) out_.close();
}

bool TrajectoryWriter::due(double time_s) const {
  return time_s >= double(next_k_) * stride_s_ - 1e-9;
}

void TrajectoryWriter::add(const Snapshot& s) {
  if (!out_.is_open()) throw TrajectoryError(where(file_) + "add() after close()");
  buf_.clear();
  put<uint32_t>(buf_, kRecordMagic);
  put<uint32_t>(buf_, 0);  // payload size, patched below
  const size_t payload_at = buf_.size();
  put<int64_t>(buf_, s.tick);
  put<double>(buf_, s.time_s);
  put<int32_t>(buf_, s.resources_collected);
  put<int32_t>(buf_, s.robots_alive);
  put<double>(buf_, s.energy_used);
  put<uint32_t>(buf_, uint32_t(s.robots.size()));
  put<uint32_t>(buf_, uint32_t(s.resources.size()));
  for (const RobotSnapshot& r : s.robots) {
    for (int k = 0; k < 3; ++k) put<float>(buf_, float(r.position[k]));
    // unit quaternion with w >= 0 (q and -q are the same rotation)
    Eigen::Quaterniond q = r.orientation.normalized();
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    put<int16_t>(buf_, quantise_q(q.w()));
    put<int16_t>(buf_, quantise_q(q.x()));
    put<int16_t>(buf_, quantise_q(q.y()));
    put<int16_t>(buf_, quantise_q(q.z()));
    put<uint8_t>(buf_, uint8_t(r.state));
    put<uint8_t>(buf_, r.carrying ? 1 : 0);
    put<uint16_t>(buf_, quantise_unit(r.battery));
    put<uint16_t>(buf_, quantise_unit(r.EU));
  }
  for (const ResourceSnapshot& r : s.resources) {
    for (int k = 0; k < 3; ++k) put<float>(buf_, float(r.position[k]));
    put<uint8_t>(buf_, r.carried ? 1 : 0);
  }
  const uint32_t payload = uint32_t(buf_.size() - payload_at);
  std::memcpy(buf_.data() + 4, &payload, 4);
  put<uint32_t>(buf_, fnv1a(buf_.data() + payload_at, payload));
  out_.write(reinterpret_cast<const char*>(buf_.data()), std::streamsize(buf_.size()));
  if (!out_) throw TrajectoryError(where(file_) + "write failed (disk full?)");
  ++samples_;
  next_k_ = std::max(next_k_ + 1, int64_t(std::floor(s.time_s / stride_s_ + 1e-9)) + 1);
}

void TrajectoryWriter::close() {
  if (!out_.is_open()) return;
  out_.flush();
  const bool ok = bool(out_);
  out_.close();
  if (!ok) throw TrajectoryError(where(file_) + "write failed on close");
}

TrajectoryReader::TrajectoryReader(const std::filesystem::path& file) : file_(file) {
  in_.open(file, std::ios::binary);
  if (!in_) throw TrajectoryError(where(file) + "cannot open trajectory file");
  unsigned char h[8 + 4 + 4 + 8 + 2];
  in_.read(reinterpret_cast<char*>(h), sizeof h);
  if (in_.gcount() >= 8 && std::memcmp(h, kMagic, 8) != 0)
    throw TrajectoryError(where(file) + "not a battswarm trajectory (bad magic)");
  if (in_.gcount() != std::streamsize(sizeof h))
    throw TrajectoryError(where(file) + "truncated header");
  const unsigned char* p = h + 8;
  header_.version = get<uint32_t>(p);
  if (header_.version != kTrajectoryVersion)
    throw TrajectoryError(where(file) + "unsupported trajectory version " +
                          std::to_string(header_.version) + " (expected " +
                          std::to_string(kTrajectoryVersion) + ")");
  header_.robots = get<uint32_t>(p);
  header_.stride_s = get<double>(p);
  const uint16_t n = get<uint16_t>(p);
  header_.method.resize(n);
  in_.read(header_.method.data(), n);
  if (in_.gcount() != n) throw TrajectoryError(where(file) + "truncated header");
  offset_ = sizeof h + n;
}

bool TrajectoryReader::next(Snapshot& s) {
  const std::string at = where(file_) + "record " + std::to_string(record_) + " at byte " +
                         std::to_string(offset_) + ": ";
  unsigned char head[8];
  in_.read(reinterpret_cast<char*>(head), 8);
  if (in_.gcount() == 0) return false;  // clean end of file
  if (in_.gcount() != 8) throw TrajectoryError(at + "truncated record header");
  const unsigned char* p = head;
  if (get<uint32_t>(p) != kRecordMagic) throw TrajectoryError(at + "bad record marker (corrupt file)");
  const uint32_t payload = get<uint32_t>(p);
  if (payload < kRecordFixed || payload > kRecordFixed + kMaxCount * kRobotBytes)
    throw TrajectoryError(at + "implausible record size " + std::to_string(payload) + " (corrupt file)");
  buf_.resize(payload + 4);
  in_.read(reinterpret_cast<char*>(buf_.data()), std::streamsize(buf_.size()));
  if (in_.gcount() != std::streamsize(buf_.size()))
    throw TrajectoryError(at + "truncated record (expected " + std::to_string(payload + 12) +
                          " bytes, file has " + std::to_string(8 + in_.gcount()) + ")");
  uint32_t sum;
  std::memcpy(&sum, buf_.data() + payload, 4);
  if (sum != fnv1a(buf_.data(), payload)) throw TrajectoryError(at + "checksum mismatch (corrupt file)");

  p = buf_.data();
  s.tick = get<int64_t>(p);
  s.time_s = get<double>(p);
  s.resources_collected = get<int32_t>(p);
  s.robots_alive = get<int32_t>(p);
  s.energy_used = get<double>(p);
  const uint32_t nr = get<uint32_t>(p), nq = get<uint32_t>(p);
  if (kRecordFixed + size_t(nr) * kRobotBytes + size_t(nq) * kResourceBytes != payload)
    throw TrajectoryError(at + "record size does not match its robot and resource counts");
  s.method = header_.method;
  s.robots.resize(nr);
  for (RobotSnapshot& r : s.robots) {
    for (int k = 0; k < 3; ++k) r.position[k] = get<float>(p);
    const double w = get<int16_t>(p) / 32767.0, x = get<int16_t>(p) / 32767.0;
    const double y = get<int16_t>(p) / 32767.0, z = get<int16_t>(p) / 32767.0;
    r.orientation = Eigen::Quaterniond(w, x, y, z).normalized();
    const uint8_t st = get<uint8_t>(p);
    if (st >= kNumStates)
      throw TrajectoryError(at + "unknown robot state " + std::to_string(st) + " (corrupt file)");
    r.state = RobotState(st);
    r.carrying = (get<uint8_t>(p) & 1) != 0;
    r.battery = get<uint16_t>(p) / 65535.0;
    r.EU = get<uint16_t>(p) / 65535.0;
  }
  s.resources.resize(nq);
  for (ResourceSnapshot& r : s.resources) {
    for (int k = 0; k < 3; ++k) r.position[k] = get<float>(p);
    r.carried = (get<uint8_t>(p) & 1) != 0;
  }
  offset_ += 8 + buf_.size();
  ++record_;
  return true;
}

std::vector<Snapshot> read_trajectory(const std::filesystem::path& file) {
  TrajectoryReader reader(file);
  std::vector<Snapshot> out;
  Snapshot s;
  while (reader.next(s)) out.push_back(s);
  return out;
}

}  // namespace battswarm
