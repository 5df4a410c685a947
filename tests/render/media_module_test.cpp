// The media module (render/media_module.h): found, loaded once, refused with one line naming the
// file when it is missing, not a module, or from another build; and not loaded by a program that
// draws nothing (every start of `battswarm` that renders no frame).
#include <sys/wait.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "render/av_encoder.h"
#include "render/gl_osmesa.h"
#include "render/media_module.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

std::string refusal(const fs::path& file) {
  try {
    load_media_module(file);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(MediaModule, TheBuildTreesModuleLoadsAndIsOurs) {
  const fs::path file = media_module_path();
  EXPECT_EQ(file.filename(), "libbattswarm_media.so");
  EXPECT_TRUE(fs::exists(file)) << file;
  const MediaModule& m = media_module();
  EXPECT_STREQ(m.build_id, BATTSWARM_MEDIA_BUILD_ID);
  EXPECT_EQ(&m, &media_module());  // loaded once
  EXPECT_EQ(&m, &load_media_module(file));  // dlopen of the same file: the same module
  // and its devices work: a frame drawn, a video probed (missing: -1 frames)
  GlRenderer gl(64, 48, 1);
  EXPECT_EQ(gl.render(Scene{}).size(), cv::Size(64, 48));
  EXPECT_EQ(probe_video("/nonexistent/v.mp4").frames, -1);
}

TEST(MediaModule, AMissingFileIsOneLineNamingIt) {
  const std::string e = refusal("/nonexistent/libbattswarm_media.so");
  EXPECT_EQ(e.rfind("cannot load the media module /nonexistent/libbattswarm_media.so (", 0), 0u) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(MediaModule, ALibraryWithoutTheEntryIsNotAModule) {
  // the C library's maths: a real shared object, loadable, with no battswarm_media_module
  const std::string e = refusal("libm.so.6");
  EXPECT_EQ(e, "libm.so.6: not a battswarm media module");
}

TEST(MediaModule, AModuleFromAnotherBuildIsRefusedBeforeUse) {
  const std::string e = refusal(TEST_OTHER_BUILD_MEDIA);
  EXPECT_EQ(e, std::string(TEST_OTHER_BUILD_MEDIA) + ": from another build of battswarm (build another-build, this program's " +
                   BATTSWARM_MEDIA_BUILD_ID + "); build or install both again");
}

// The libraries a command loads, as the dynamic loader lists them (LD_DEBUG=libs).
std::string loaded_by(const std::string& args) {
  const std::string cmd = "LD_DEBUG=libs " BATTSWARM_BINARY " " + args + " 2>&1 >/dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return "";
  std::string out;
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  ::pclose(p);
  return out;
}

TEST(MediaModule, AProgramThatDrawsNothingLoadsNeitherOSMesaNorFFmpeg) {
  const std::string check = loaded_by("check " BATTSWARM_SOURCE_DIR "/configs/paper.yaml");
  ASSERT_NE(check.find("libyaml-cpp"), std::string::npos) << "LD_DEBUG listed nothing:\n" << check.substr(0, 2000);
  for (const char* lib : {"libOSMesa", "libavcodec", "libavformat", "libswscale", "libLLVM", "libbattswarm_media"})
    EXPECT_EQ(check.find(lib), std::string::npos) << "`battswarm check` loaded " << lib;
}


// A program installed beside a broken module (PREFIX/bin and PREFIX/lib/battswarm, as `cmake
// --install` lays them out): a run that draws fails at once with the module's own line and keeps
// nothing; one that draws nothing does not need the module at all.
TEST(MediaModule, ABrokenInstalledModuleFailsADrawingRunWithItsOwnLine) {
  const fs::path prefix = fs::temp_directory_path() / ("battswarm-media-" + std::to_string(::getpid()));
  fs::remove_all(prefix);
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "lib" / "battswarm");
  fs::copy_file(BATTSWARM_BINARY, prefix / "bin" / "battswarm");
  const fs::path broken = prefix / "lib" / "battswarm" / "libbattswarm_media.so";
  { std::FILE* f = std::fopen(broken.c_str(), "w"); ASSERT_NE(f, nullptr); std::fputs("not a library\n", f); std::fclose(f); }
  const std::string bin = (prefix / "bin" / "battswarm").string();
  const std::string cfg = BATTSWARM_SOURCE_DIR "/configs/paper.yaml";
  const std::string out = (prefix / "out").string();
  const std::string run = bin + " run " + cfg + " swarm.size=2 stop.time_limit_s=2 render.video=true -o " + out + " -q 2>&1";
  FILE* p = ::popen(run.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string text;
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) text.append(buf, n);
  const int status = ::pclose(p);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != 0) << text;
  EXPECT_NE(text.find("battswarm run: cannot load the media module " + broken.string() + " ("), std::string::npos) << text;
  EXPECT_EQ(text.find("video writer"), std::string::npos) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_FALSE(fs::exists(out)) << "the failed run left " << out;
  // a run without video never loads it
  EXPECT_EQ(std::system((bin + " run " + cfg + " swarm.size=2 stop.time_limit_s=2 -o " + out + " -q > /dev/null 2>&1").c_str()), 0);
  EXPECT_TRUE(fs::exists(fs::path(out) / "summary.csv"));
  fs::remove_all(prefix);
}

}  // namespace
}  // namespace battswarm
