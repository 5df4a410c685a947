// The media module (render/media_module.h): found, loaded once, refused with one line naming the
// file when it is missing, not a module, or from another build; and not loaded by a program that
// draws nothing (every start of `battswarm` that renders no frame).
#include <sys/wait.h>

#include <cstdio>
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
  EXPECT_EQ(e.rfind("render: cannot load the media module /nonexistent/libbattswarm_media.so (", 0), 0u) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(MediaModule, ALibraryWithoutTheEntryIsNotAModule) {
  // the C library's maths: a real shared object, loadable, with no battswarm_media_module
  const std::string e = refusal("libm.so.6");
  EXPECT_EQ(e, "render: libm.so.6: not a battswarm media module");
}

TEST(MediaModule, AModuleFromAnotherBuildIsRefusedBeforeUse) {
  const std::string e = refusal(TEST_OTHER_BUILD_MEDIA);
  EXPECT_EQ(e, std::string("render: ") + TEST_OTHER_BUILD_MEDIA + ": from another build of battswarm (build another-build, this program's " +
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

}  // namespace
}  // namespace battswarm
