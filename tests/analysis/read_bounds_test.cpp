// Every file the analysis reads has a size bound, checked before the first byte is read and
// counted while reading (a pipe has no size to check).
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "analysis/csv.h"
#include "analysis/study.h"
#include "tests/analysis/synth.h"

namespace battswarm::analysis {
namespace {

namespace fs = std::filesystem;
using testing::error_of;

struct Folder {
  Folder() : path(fs::temp_directory_path() / ("read-bounds-" + std::to_string(::getpid()))) { fs::create_directories(path); }
  ~Folder() { fs::remove_all(path); }
  std::string file(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return (path / name).string();
  }
  fs::path path;
};

TEST(ReadBounds, ACsvAboveItsBoundIsRefusedBeforeItIsRead) {
  Folder d;
  std::string text = "a,b\n";
  while (text.size() < 2000) text += "1,2\n";
  const std::string p = d.file("t.csv", text);
  EXPECT_EQ(error_of([&] { CsvTable::read(p, false, 1000); }),
            p + ": file too large (got " + std::to_string(text.size()) + " bytes, expected at most 1000)");
  EXPECT_EQ(CsvTable::read(p, false, text.size()).rows(), (text.size() - 4) / 4);  // at the bound: read
  EXPECT_EQ(kMaxCsvBytes, size_t(256) << 20);
}

TEST(ReadBounds, APipeIsCountedAsItIsRead) {
  std::signal(SIGPIPE, SIG_IGN);  // the writer's end closes under it once the reader refuses
  Folder d;
  const fs::path fifo = d.path / "p.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    std::string row = "a,b\n";
    for (int i = 0; i < 100000 && ::write(fd, row.data(), row.size()) > 0; ++i) row = "1,2\n";
    ::close(fd);
  });
  EXPECT_EQ(error_of([&] { CsvTable::read(fifo.string(), false, 100000); }),
            fifo.string() + ": file too large (got more than 100000 bytes, expected at most 100000)");
  writer.join();
}

TEST(ReadBounds, TextFilesToo) {
  Folder d;
  const std::string p = d.file("provenance.json", std::string(3000, 'x'));
  EXPECT_EQ(error_of([&] { read_text_bounded(p, 2999); }),
            p + ": file too large (got 3000 bytes, expected at most 2999)");
  EXPECT_EQ(read_text_bounded(p, 3000).size(), 3000u);
  EXPECT_EQ(error_of([&] { check_file_size(p, 100); }), p + ": file too large (got 3000 bytes, expected at most 100)");
  EXPECT_EQ(error_of([&] { check_file_size((d.path / "missing").string(), 100); }), "");  // its reader says so
}

}  // namespace
}  // namespace battswarm::analysis
