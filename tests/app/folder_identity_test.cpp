// The pieces that tell folders and batches apart: SHA-256 against FIPS 180-4's examples, the
// batch-folder marker, the advisory folder lock, and the resolved-config digest.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include "app/batch_files.h"
#include "app/folder_lock.h"
#include "app/sha256.h"
#include "app_test_util.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
using testing::write_file;

TEST(Sha256, MatchesTheStandardsExamples) {
  // FIPS 180-4 / NIST CSRC example values
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // a million 'a', added in uneven pieces: the block boundary handling
  Sha256 s;
  const std::string piece(997, 'a');
  size_t added = 0;
  for (; added + piece.size() <= 1000000; added += piece.size()) s.add(piece);
  s.add(std::string(1000000 - added, 'a'));
  EXPECT_EQ(s.hex(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, OfAFileIsOfItsBytes) {
  TempDir dir;
  write_file(dir / "f", "abc");
  EXPECT_EQ(sha256_file_hex(dir / "f"), sha256_hex("abc"));
  EXPECT_THROW(sha256_file_hex(dir / "absent"), std::runtime_error);
}

TEST(FolderKind, OnlyTheVersionRecordMarksABatchFolder) {
  TempDir dir;
  EXPECT_EQ(folder_kind(dir / "absent"), FolderKind::Absent);
  fs::create_directories(dir / "empty");
  EXPECT_EQ(folder_kind(dir / "empty"), FolderKind::Empty);
  write_file(dir / "lockonly" / FolderLock::kFileName, "");
  EXPECT_EQ(folder_kind(dir / "lockonly"), FolderKind::Empty);
  write_file(dir / "file", "x");
  EXPECT_EQ(folder_kind(dir / "file"), FolderKind::NotFolder);
  // a user's project that happens to hold configs/ and runs/ and a manifest is not a batch
  write_file(dir / "project/configs/old.yaml", "x");
  write_file(dir / "project/runs/a.txt", "x");
  write_file(dir / "project/manifest.csv", "run_id,seed\n");
  write_file(dir / "project/version.yaml", "version: 2\n");
  EXPECT_EQ(folder_kind(dir / "project"), FolderKind::Other);
  write_file(dir / "batch/version.yaml", version_record());
  EXPECT_EQ(folder_kind(dir / "batch"), FolderKind::Batch);
  // a link named version.yaml to a real record is not the folder's own marker
  fs::create_directories(dir / "linked");
  fs::create_symlink(dir / "batch/version.yaml", dir / "linked/version.yaml");
  EXPECT_EQ(folder_kind(dir / "linked"), FolderKind::Other);
}

TEST(FolderLock, ASecondWriterIsRefusedWithTheHolderAndADeadHolderBlocksNothing) {
  TempDir dir;
  {
    FolderLock first(dir.path(), "batch");
    // another process (flock is per open file: a child's own open conflicts like a stranger's)
    const pid_t pid = ::fork();
    if (pid == 0) {
      try {
        FolderLock second(dir.path(), "merge");
      } catch (const FolderBusy& e) {
        const std::string m = e.what();
        const bool named = m.find("battswarm batch (pid " + std::to_string(::getppid()) + " on ") != std::string::npos;
        ::_exit(named ? 3 : 4);
      } catch (...) {
        ::_exit(5);
      }
      ::_exit(6);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 3);  // refused, naming the holder's verb and pid
  }
  // a holder killed with SIGKILL leaves the file but no lock
  const pid_t holder = ::fork();
  if (holder == 0) {
    FolderLock l(dir.path(), "batch");
    ::pause();
    ::_exit(0);
  }
  for (int i = 0; i < 200; ++i) {
    std::string text;
    if (std::ifstream f(dir / FolderLock::kFileName); std::getline(f, text), text.find(std::to_string(holder)) != std::string::npos) break;
    ::usleep(10000);
  }
  ::kill(holder, SIGKILL);
  ::waitpid(holder, nullptr, 0);
  EXPECT_NO_THROW(FolderLock again(dir.path(), "batch"));
}

BatchRun run_of(int index, int size) {
  BatchRun r;
  r.index = index;
  r.id = "seed=" + std::to_string(index);
  r.seed = static_cast<uint64_t>(index);
  r.config.seed = r.seed;
  r.config.swarm.size = size;
  return r;
}

TEST(ResolvedDigest, SameManifestDifferentResolvedConfigsDiffer) {
  BatchSpec a;
  a.name = "b";
  a.runs = {run_of(0, 2), run_of(1, 2)};
  BatchSpec b = a;
  EXPECT_EQ(resolved_digest_text(a), resolved_digest_text(b));
  b.runs[1].config.swarm.size = 6;  // a base file edited: same ids, same manifest
  EXPECT_EQ(manifest_csv(a), manifest_csv(b));
  EXPECT_NE(resolved_digest_text(a), resolved_digest_text(b));
  EXPECT_EQ(resolved_digest_text(a).size(), 64 + std::string("  manifest and 2 resolved run configs\n").size() + 64 + std::string("  manifest.csv\n").size());
}

}  // namespace
}  // namespace battswarm
