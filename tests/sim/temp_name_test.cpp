// The one reading of battswarm's temporary names (sim/temp_name.h): what the places that remove
// temporaries (run, batch, tune, render) accept, and the look-alikes a user's file may have.
#include "sim/temp_name.h"

#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace battswarm {
namespace {

TEST(TempName, ReadsWhatBattswarmWritesWithItsPid) {
  const std::string own = "out.tmp-" + std::to_string(::getpid());
  const auto t = split_temp_name(own);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->base, "out");
  EXPECT_EQ(t->pid, long(::getpid()));
  // the last .tmp- counts: a batch worker's run sibling is <id>.tmp-N.tmp-M
  const auto inner = split_temp_name("000001.tmp-12.tmp-345");
  ASSERT_TRUE(inner);
  EXPECT_EQ(inner->base, "000001.tmp-12");
  EXPECT_EQ(inner->pid, 345);
  const auto staged = split_staged_name("video.tmp-4711.mp4", ".mp4");
  ASSERT_TRUE(staged);
  EXPECT_EQ(staged->base, "video");
  EXPECT_EQ(staged->pid, 4711);
  EXPECT_EQ(split_temp_name("x.tmp-2147483647")->pid, 2147483647L);
}

TEST(TempName, LookAlikesAreNotTemporaries) {
  for (const char* name : {"video.tmp-1-notes.txt", "out.tmp-", "out.tmp-0", "out.tmp-007", "out.tmp-12a",
                           "out.tmp-+12", "out.tmp--12", "out.tmp-2147483648", "out.tmp-99999999999", "out.tmp-1 ",
                           "out.tmp-١٢", "out", "tmp-12", "out.TMP-12"})
    EXPECT_FALSE(split_temp_name(name)) << name;
  EXPECT_TRUE(split_temp_name(".tmp-12"));  // a temporary of a name that starts with a dot
  for (const char* name : {"video.tmp-1-notes.mp4", "video.tmp-12.mp4.txt", "video.tmp-12", ".mp4",
                           "video.tmp-012.mp4", "video.mp4"})
    EXPECT_FALSE(split_staged_name(name, ".mp4")) << name;
  EXPECT_FALSE(split_staged_name("video.tmp-12.mp4", ""));
}

}  // namespace
}  // namespace battswarm
