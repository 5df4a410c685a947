// trajectory.bin writer and reader. Little-endian fields, packed, no padding; one FNV-1a
// checksum per record so that a corrupt file is an error rather than a wrong video, and an end
// record so that a file cut short is one too.
#include "sim/trajectory.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace battswarm {
namespace {

static_assert(std::endian::native == std::endian::little, "trajectory.bin is little-endian");

constexpr char kMagic[8] = {'B', 'S', 'W', 'T', 'R', 'A', 'J', '\0'};
constexpr size_t kHeaderFixed = 8 + 4 + 4 + 8 + 2;  // magic .. method length
constexpr uint32_t kRecordMagic = 0x50414E53;  // "SNAP"
constexpr uint32_t kEndMagic = 0x454E4F44;     // "DONE"
constexpr size_t kRecordFixed = 8 + 8 + 4 + 4 + 8 + 4 + 4;  // tick .. n_resources
constexpr size_t kRobotBytes = 12 + 8 + 1 + 1 + 2 + 2;
constexpr size_t kResourceBytes = 12 + 1;
constexpr uint32_t kEndPayload = 8 + 8 + 8;           // samples, last tick, last time
constexpr uint64_t kEndBytes = 8 + kEndPayload + 4;  // marker, size, payload, checksum
// the config's own limits (sim/config.h): swarm.size, resources.on_field, kMaxMetres
constexpr uint32_t kMaxRobots = 100000;
constexpr uint32_t kMaxResources = 100000 + kMaxRobots;  // on the floor, and carried
constexpr double kMaxCoordinate = 1000.0 + 1.0;  // m: kMaxMetres and a margin
constexpr double kMinStride = 0.001, kMaxStride = 1e6;  // s, render.stride_s's range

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

// The shortest of %.15g .. %.17g that reads back as v.
std::string num(double v) {
  char b[32];
  for (int p = 15; p <= 17; ++p) {
    std::snprintf(b, sizeof b, "%.*g", p, v);
    if (std::strtod(b, nullptr) == v) break;
  }
  return b;
}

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
  last_tick_ = s.tick;
  last_time_s_ = s.time_s;
  next_k_ = std::max(next_k_ + 1, int64_t(std::floor(s.time_s / stride_s_ + 1e-9)) + 1);
}

void TrajectoryWriter::close() {
  if (!out_.is_open()) return;
  buf_.clear();
  put<uint32_t>(buf_, kEndMagic);
  put<uint32_t>(buf_, kEndPayload);
  put<int64_t>(buf_, samples_);
  put<int64_t>(buf_, last_tick_);
  put<double>(buf_, last_time_s_);
  put<uint32_t>(buf_, fnv1a(buf_.data() + 8, kEndPayload));
  out_.write(reinterpret_cast<const char*>(buf_.data()), std::streamsize(buf_.size()));
  out_.flush();
  const bool ok = bool(out_);
  out_.close();
  if (!ok) throw TrajectoryError(where(file_) + "write failed on close");
}

TrajectoryReader::TrajectoryReader(const std::filesystem::path& file) : file_(file) { open(std::nullopt); }

TrajectoryReader::TrajectoryReader(const std::filesystem::path& file, const RunConfig& config) : file_(file) {
  open(config);
}

void TrajectoryReader::open(const std::optional<RunConfig>& cfg) {
  const std::string w = where(file_);
  in_.open(file_, std::ios::binary);
  if (!in_) throw TrajectoryError(w + "cannot open trajectory file");
  in_.seekg(0, std::ios::end);
  file_size_ = uint64_t(std::max<std::streamoff>(in_.tellg(), 0));
  in_.seekg(0);
  unsigned char h[kHeaderFixed] = {};
  in_.read(reinterpret_cast<char*>(h), std::streamsize(std::min<uint64_t>(file_size_, kHeaderFixed)));
  if (file_size_ >= 8 && std::memcmp(h, kMagic, 8) != 0)
    throw TrajectoryError(w + "not a battswarm trajectory (bad magic)");
  if (file_size_ < kHeaderFixed || in_.gcount() != std::streamsize(kHeaderFixed))
    throw TrajectoryError(w + "truncated header (got " + std::to_string(file_size_) + " bytes, expected at least " +
                          std::to_string(kHeaderFixed) + ")");
  const unsigned char* p = h + 8;
  header_.version = get<uint32_t>(p);
  if (header_.version == 1)
    throw TrajectoryError(w + "header at byte 8: format version 1, written by an older battswarm without an end "
                              "record, so a cut one cannot be told from a whole one (expected version " +
                          std::to_string(kTrajectoryVersion) + "; record the run again)");
  if (header_.version != kTrajectoryVersion)
    throw TrajectoryError(w + "header at byte 8: unsupported trajectory version " + std::to_string(header_.version) +
                          " (expected " + std::to_string(kTrajectoryVersion) + ")");
  header_.robots = get<uint32_t>(p);
  if (header_.robots < 1 || header_.robots > kMaxRobots)
    throw TrajectoryError(w + "header at byte 12: implausible swarm size (got " + std::to_string(header_.robots) +
                          ", expected 1 to " + std::to_string(kMaxRobots) + ")");
  header_.stride_s = get<double>(p);
  if (!(header_.stride_s >= kMinStride && header_.stride_s <= kMaxStride))
    throw TrajectoryError(w + "header at byte 16: implausible stride_s (got " + num(header_.stride_s) +
                          ", expected a value in [0.001, 1000000] s)");
  const uint16_t n = get<uint16_t>(p);
  if (n == 0 || n > file_size_ - kHeaderFixed)
    throw TrajectoryError(w + "header at byte 24: bad method name length (got " + std::to_string(n) +
                          ", expected 1 to " + std::to_string(std::min<uint64_t>(65535, file_size_ - kHeaderFixed)) +
                          ", the bytes left in the file)");
  header_.method.resize(n);
  in_.read(header_.method.data(), n);
  if (in_.gcount() != n) throw TrajectoryError(w + "header at byte 26: cannot read the method name");
  if (std::any_of(header_.method.begin(), header_.method.end(), [](unsigned char c) { return c <= 0x20 || c >= 0x7f; }))
    throw TrajectoryError(w + "header at byte 26: the method name holds unprintable bytes (corrupt file)");
  offset_ = kHeaderFixed + n;

  // the positions a record may hold, and how many resources
  limits_ = {-1.0, kMaxCoordinate, -1.0, kMaxCoordinate, -kMaxCoordinate, kMaxCoordinate, kMaxResources, 0.0, 0.0};
  // resources on the floor (resources.on_field at most) and those carried (one per robot at most)
  if (cfg) {
    const std::string cf = "the run's config";
    if (header_.robots != uint32_t(cfg->swarm.size))
      throw TrajectoryError(w + "header at byte 12: swarm size " + std::to_string(header_.robots) +
                            " does not match the config (got swarm.size " + std::to_string(cfg->swarm.size) +
                            ", expected " + std::to_string(header_.robots) + ", the size of the recorded run)");
    if (header_.method != cfg->method)
      throw TrajectoryError(w + "header at byte 26: method \"" + header_.method + "\" does not match the config (got method " +
                            cfg->method + ", expected " + header_.method + ", the method of the recorded run)");
    // robots stay inside the walls (the arena monitor fails a run otherwise), resources too
    const double margin = 1.0;  // m: walls, a robot leaning on them, rounding
    limits_ = {-margin, cfg->arena.size_x + margin, -margin, cfg->arena.size_y + margin,
               -margin, cfg->arena.wall_height + 10.0, uint32_t(cfg->resources.on_field + cfg->swarm.size),
               1.0 / cfg->physics.control_hz, cfg->stop.time_limit_s};
  }
  read_end();
}

void TrajectoryReader::read_end() {
  const std::string w = where(file_);
  if (file_size_ - offset_ < kEndBytes) locate_cut();
  unsigned char e[kEndBytes];
  in_.seekg(std::streamoff(file_size_ - kEndBytes));
  in_.read(reinterpret_cast<char*>(e), kEndBytes);
  const unsigned char* p = e;
  const uint32_t marker = get<uint32_t>(p), size = get<uint32_t>(p);
  uint32_t sum;
  std::memcpy(&sum, e + 8 + kEndPayload, 4);
  if (in_.gcount() != std::streamsize(kEndBytes) || marker != kEndMagic || size != kEndPayload ||
      sum != fnv1a(e + 8, kEndPayload))
    locate_cut();
  end_.samples = get<int64_t>(p);
  end_.last_tick = get<int64_t>(p);
  end_.last_time_s = get<double>(p);
  data_end_ = file_size_ - kEndBytes;
  const std::string at_end = w + "end record at byte " + std::to_string(data_end_) + ": ";
  const uint64_t min_record = 12 + kRecordFixed + uint64_t(header_.robots) * kRobotBytes;
  if (end_.samples < 1)
    throw TrajectoryError(at_end + "no samples (got 0 records, expected at least 1)");
  if (uint64_t(end_.samples) > (data_end_ - offset_) / min_record)
    throw TrajectoryError(at_end + "counts " + std::to_string(end_.samples) + " records, more than the " +
                          std::to_string(data_end_ - offset_) + " bytes before it can hold (corrupt file)");
  if (end_.last_tick < 0 || !std::isfinite(end_.last_time_s) || end_.last_time_s < 0)
    throw TrajectoryError(at_end + "bad last tick or time (got tick " + std::to_string(end_.last_tick) + ", " +
                          num(end_.last_time_s) + " s, expected both >= 0)");
  in_.seekg(std::streamoff(offset_));
}

void TrajectoryReader::locate_cut() {
  // walk the record headers (seeking over the payloads) to the place where the file breaks off
  const std::string w = where(file_);
  uint64_t pos = offset_;
  int64_t k = 0;
  const auto at = [&] { return w + "record " + std::to_string(k) + " at byte " + std::to_string(pos) + ": "; };
  while (pos < file_size_) {
    const uint64_t left = file_size_ - pos;
    unsigned char head[8];
    in_.seekg(std::streamoff(pos));
    in_.read(reinterpret_cast<char*>(head), std::streamsize(std::min<uint64_t>(left, 8)));
    const unsigned char* p = head;
    if (left < 8)
      throw TrajectoryError(at() + "truncated record header (got " + std::to_string(left) + " of 8 bytes; the file is cut short)");
    const uint32_t marker = get<uint32_t>(p), payload = get<uint32_t>(p);
    if (marker == kEndMagic) {
      if (left < kEndBytes)
        throw TrajectoryError(at() + "truncated end record (got " + std::to_string(left) + " of " +
                              std::to_string(kEndBytes) + " bytes; the file is cut short)");
      throw TrajectoryError(at() + (left > kEndBytes ? "end record followed by " + std::to_string(left - kEndBytes) +
                                                           " more bytes (expected it last)"
                                                     : std::string("damaged end record (checksum mismatch)")));
    }
    if (marker != kRecordMagic) throw TrajectoryError(at() + "bad record marker (corrupt file)");
    check_record_size(payload, at());
    if (uint64_t(payload) + 12 > left)
      throw TrajectoryError(at() + "truncated record (expected " + std::to_string(payload + 12) + " bytes, file has " +
                            std::to_string(left) + "; the file is cut short)");
    pos += uint64_t(payload) + 12;
    ++k;
  }
  throw TrajectoryError(at() + "no end record: the file ends after " + std::to_string(k) +
                        " whole records (cut short, or its run did not finish)");
}

void TrajectoryReader::check_record_size(uint32_t payload, const std::string& where) const {
  const uint64_t most = kRecordFixed + uint64_t(header_.robots) * kRobotBytes + uint64_t(limits_.max_resources) * kResourceBytes;
  if (payload < kRecordFixed || payload > most)
    throw TrajectoryError(where + "implausible record size (got " + std::to_string(payload) + " bytes, expected " +
                          std::to_string(kRecordFixed) + " to " + std::to_string(most) + " for " +
                          std::to_string(header_.robots) + " robots and at most " +
                          std::to_string(limits_.max_resources) + " resources)");
}

std::string TrajectoryReader::at() const {
  return where(file_) + "record " + std::to_string(record_) + " at byte " + std::to_string(offset_) + ": ";
}

bool TrajectoryReader::next(Snapshot& s) {
  if (offset_ == data_end_) {
    if (record_ != end_.samples)
      throw TrajectoryError(at() + "the end record counts " + std::to_string(end_.samples) + " records (got " +
                            std::to_string(record_) + ")");
    return false;
  }
  const uint64_t left = data_end_ - offset_;  // bytes up to the end record
  unsigned char head[8];
  if (left < 8) throw TrajectoryError(at() + "truncated record header (got " + std::to_string(left) + " of 8 bytes before the end record)");
  in_.read(reinterpret_cast<char*>(head), 8);
  if (in_.gcount() != 8) throw TrajectoryError(at() + "read failed");
  const unsigned char* p = head;
  if (get<uint32_t>(p) != kRecordMagic) throw TrajectoryError(at() + "bad record marker (corrupt file)");
  const uint32_t payload = get<uint32_t>(p);
  // checked against the header's swarm size and the bytes left before anything is allocated
  check_record_size(payload, at());
  if (uint64_t(payload) + 12 > left)
    throw TrajectoryError(at() + "truncated record (expected " + std::to_string(payload + 12) + " bytes, " +
                          std::to_string(left) + " left before the end record)");
  buf_.resize(payload + 4);
  in_.read(reinterpret_cast<char*>(buf_.data()), std::streamsize(buf_.size()));
  if (in_.gcount() != std::streamsize(buf_.size())) throw TrajectoryError(at() + "read failed");
  uint32_t sum;
  std::memcpy(&sum, buf_.data() + payload, 4);
  if (sum != fnv1a(buf_.data(), payload)) throw TrajectoryError(at() + "checksum mismatch (corrupt file)");

  p = buf_.data();
  s.tick = get<int64_t>(p);
  s.time_s = get<double>(p);
  s.resources_collected = get<int32_t>(p);
  s.robots_alive = get<int32_t>(p);
  s.energy_used = get<double>(p);
  const uint32_t nr = get<uint32_t>(p), nq = get<uint32_t>(p);
  if (nr != header_.robots)
    throw TrajectoryError(at() + "robot count does not match the header (got " + std::to_string(nr) + ", expected " +
                          std::to_string(header_.robots) + ")");
  if (nq > limits_.max_resources)
    throw TrajectoryError(at() + "too many resources (got " + std::to_string(nq) + ", expected at most " +
                          std::to_string(limits_.max_resources) + ")");
  if (kRecordFixed + size_t(nr) * kRobotBytes + size_t(nq) * kResourceBytes != payload)
    throw TrajectoryError(at() + "record size does not match its robot and resource counts");
  s.method = header_.method;
  s.robots.resize(nr);
  for (size_t i = 0; i < nr; ++i) {
    RobotSnapshot& r = s.robots[i];
    const std::string robot = "robot " + std::to_string(i) + ": ";
    for (int k = 0; k < 3; ++k) r.position[k] = get<float>(p);
    const int16_t qw = get<int16_t>(p), qx = get<int16_t>(p), qy = get<int16_t>(p), qz = get<int16_t>(p);
    const Eigen::Quaterniond q(qw / 32767.0, qx / 32767.0, qy / 32767.0, qz / 32767.0);
    // written as a unit quaternion with w >= 0, to 1/32767 per component
    if (qw < 0 || std::abs(q.norm() - 1.0) > 1e-3)
      throw TrajectoryError(at() + robot + "not a unit quaternion (got " + std::to_string(qw) + ", " + std::to_string(qx) +
                            ", " + std::to_string(qy) + ", " + std::to_string(qz) + " / 32767, expected w >= 0 and norm 1)");
    r.orientation = q.normalized();
    const uint8_t st = get<uint8_t>(p);
    if (st >= kNumStates)
      throw TrajectoryError(at() + robot + "unknown robot state (got " + std::to_string(st) + ", expected 0 to " +
                            std::to_string(kNumStates - 1) + ")");
    r.state = RobotState(st);
    const uint8_t flags = get<uint8_t>(p);
    if (flags > 1) throw TrajectoryError(at() + robot + "unknown flags (got " + std::to_string(flags) + ", expected 0 or 1)");
    r.carrying = flags == 1;
    r.battery = get<uint16_t>(p) / 65535.0;
    r.EU = get<uint16_t>(p) / 65535.0;
  }
  s.resources.resize(nq);
  for (ResourceSnapshot& r : s.resources) {
    for (int k = 0; k < 3; ++k) r.position[k] = get<float>(p);
    const uint8_t flags = get<uint8_t>(p);
    if (flags > 1)
      throw TrajectoryError(at() + "resource " + std::to_string(&r - s.resources.data()) +
                            ": unknown flags (got " + std::to_string(flags) + ", expected 0 or 1)");
    r.carried = flags == 1;
  }
  check_record(s);
  prev_tick_ = s.tick;
  prev_time_ = s.time_s;
  prev_collected_ = s.resources_collected;
  prev_energy_ = s.energy_used;
  offset_ += 8 + buf_.size();
  ++record_;
  if (offset_ == data_end_ && (record_ != end_.samples || s.tick != end_.last_tick || s.time_s != end_.last_time_s))
    throw TrajectoryError(where(file_) + "end record at byte " + std::to_string(data_end_) +
                          ": does not match the records (got " + std::to_string(end_.samples) + " records to tick " +
                          std::to_string(end_.last_tick) + ", expected " + std::to_string(record_) + " to tick " +
                          std::to_string(s.tick) + ")");
  return true;
}

void TrajectoryReader::check_record(const Snapshot& s) const {
  const std::string a = at();
  if (s.tick < 0) throw TrajectoryError(a + "negative tick (got " + std::to_string(s.tick) + ", expected >= 0)");
  if (s.tick <= prev_tick_)
    throw TrajectoryError(a + "tick does not increase (got " + std::to_string(s.tick) + ", expected > " +
                          std::to_string(prev_tick_) + ", the tick of the record before)");
  if (!std::isfinite(s.time_s) || s.time_s < 0)
    throw TrajectoryError(a + "bad time (got " + num(s.time_s) + ", expected a finite time >= 0 s)");
  if (record_ > 0 && s.time_s <= prev_time_)
    throw TrajectoryError(a + "time does not increase (got " + num(s.time_s) + " s, expected > " + num(prev_time_) +
                          " s, the time of the record before)");
  if (limits_.dt > 0) {
    const double expect = double(s.tick) * limits_.dt;
    if (std::abs(s.time_s - expect) > 1e-9 * std::max(1.0, expect))
      throw TrajectoryError(a + "time does not match the tick (got " + num(s.time_s) + " s at tick " +
                            std::to_string(s.tick) + ", expected " + num(expect) + " s at the config's " +
                            num(1.0 / limits_.dt) + " Hz)");
    if (s.time_s > limits_.time_limit_s + limits_.dt)
      throw TrajectoryError(a + "time after the end of the run (got " + num(s.time_s) + " s, expected <= stop.time_limit_s " +
                            num(limits_.time_limit_s) + ")");
  }
  if (s.resources_collected < prev_collected_)
    throw TrajectoryError(a + "resources collected decrease (got " + std::to_string(s.resources_collected) +
                          ", expected >= " + std::to_string(prev_collected_) + ")");
  int alive = 0;
  for (const RobotSnapshot& r : s.robots) alive += r.state != RobotState::Lost;
  if (s.robots_alive != alive)
    throw TrajectoryError(a + "robots alive does not match the robots' states (got " + std::to_string(s.robots_alive) +
                          ", expected " + std::to_string(alive) + ")");
  if (!std::isfinite(s.energy_used) || s.energy_used < prev_energy_)
    throw TrajectoryError(a + "energy used is not finite and increasing (got " + num(s.energy_used) +
                          ", expected >= " + num(prev_energy_) + ")");
  const auto check_position = [&](const Eigen::Vector3d& x, const std::string& what) {
    const Limits& L = limits_;
    if (!(x.x() >= L.x_min && x.x() <= L.x_max && x.y() >= L.y_min && x.y() <= L.y_max && x.z() >= L.z_min &&
          x.z() <= L.z_max))
      throw TrajectoryError(a + what + ": position outside the arena (got (" + num(x.x()) + ", " + num(x.y()) + ", " +
                            num(x.z()) + ") m, expected x in [" + num(L.x_min) + ", " + num(L.x_max) + "], y in [" +
                            num(L.y_min) + ", " + num(L.y_max) + "], z in [" + num(L.z_min) + ", " + num(L.z_max) + "])");
  };
  for (size_t i = 0; i < s.robots.size(); ++i) check_position(s.robots[i].position, "robot " + std::to_string(i));
  for (size_t i = 0; i < s.resources.size(); ++i) check_position(s.resources[i].position, "resource " + std::to_string(i));
}

std::vector<Snapshot> read_trajectory(const std::filesystem::path& file) {
  TrajectoryReader reader(file);
  std::vector<Snapshot> out;
  Snapshot s;
  while (reader.next(s)) out.push_back(s);
  return out;
}

}  // namespace battswarm
