// The CSV reader: good files parse; malformed and truncated ones name the file, line and column.
#include "analysis/csv.h"

#include <gtest/gtest.h>

#include "tests/analysis/synth.h"

namespace battswarm::analysis {
namespace {

using testing::error_of;
using namespace std::string_literals;

TEST(Csv, ParsesTypedColumns) {
  const CsvTable t = CsvTable::parse("a,b,c\n1,2.5,x\n-3,,\"q,\"\"uoted\"\"\"\n", "t.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.integer(0, t.col("a")), 1);
  EXPECT_DOUBLE_EQ(t.num(0, t.col("b")), 2.5);
  EXPECT_FALSE(t.num_opt(1, t.col("b")).has_value());
  EXPECT_EQ(t.str(1, t.col("c")), "q,\"uoted\"");
  EXPECT_EQ(t.line(1), 3);
}

TEST(Csv, CrLfLines) {
  const CsvTable t = CsvTable::parse("a,b\r\n1,2\r\n", "t.csv");
  EXPECT_DOUBLE_EQ(t.num(0, 1), 2);
}

TEST(Csv, TruncatedRowNamesFileLineAndColumn) {
  const std::string e = error_of([] { CsvTable::parse("a,b,c\n1,2,3\n4,5\n", "dir/runs.csv"); });
  EXPECT_NE(e.find("dir/runs.csv:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected 3 cells, got 2"), std::string::npos) << e;
  EXPECT_NE(e.find("'c'"), std::string::npos) << e;
}

TEST(Csv, TruncatedFileWithoutFinalNewline) {
  const std::string e = error_of([] { CsvTable::parse("a,b\n1,2\n3,4", "x/timeseries.csv"); });
  EXPECT_NE(e.find("x/timeseries.csv:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  const std::string q = error_of([] { CsvTable::parse("a,b\n1,\"abc\n", "q.csv"); });
  EXPECT_NE(q.find("q.csv:2:"), std::string::npos) << q;
  EXPECT_NE(q.find("quoted"), std::string::npos) << q;
}

TEST(Csv, MalformedCellNamesColumn) {
  const CsvTable t = CsvTable::parse("a,eta\n1,0.5\n2,0.5x\n3,\n4,1.5\n", "m.csv");
  EXPECT_DOUBLE_EQ(t.num(0, 1), 0.5);
  const std::string e = error_of([&] { t.num(1, 1); });
  EXPECT_NE(e.find("m.csv:3: column 'eta'"), std::string::npos) << e;
  EXPECT_NE(e.find("0.5x"), std::string::npos) << e;
  const std::string empty = error_of([&] { t.num(2, 1); });
  EXPECT_NE(empty.find("m.csv:4: column 'eta'"), std::string::npos) << empty;
  const std::string frac = error_of([&] { t.integer(3, 1); });
  EXPECT_NE(frac.find("m.csv:5: column 'eta': expected an integer"), std::string::npos) << frac;
}

TEST(Csv, NonFiniteAndHexNumbersAreRefused) {
  const CsvTable t = CsvTable::parse("eta\nnan\ninf\n-Infinity\nNAN(1)\n0x1p3\n1e999\n1e308\n1.7976931348623157e308\n4.9e-324\n",
                                     "n.csv");
  for (size_t r : {0u, 1u, 2u, 3u}) {
    const std::string e = error_of([&] { t.num_opt(r, 0); });
    EXPECT_EQ(e, "n.csv:" + std::to_string(r + 2) + ": column 'eta': expected a finite number, got \"" + t.str(r, 0) + "\"");
  }
  EXPECT_EQ(error_of([&] { t.num(4, 0); }), "n.csv:6: column 'eta': expected a number, got \"0x1p3\"");
  EXPECT_EQ(error_of([&] { t.num(5, 0); }), "n.csv:7: column 'eta': number out of range \"1e999\"");
  // huge and tiny finite numbers are numbers
  EXPECT_DOUBLE_EQ(t.num(6, 0), 1e308);
  EXPECT_DOUBLE_EQ(t.num(7, 0), 1.7976931348623157e308);
  EXPECT_GT(t.num(8, 0), 0);
}

TEST(Csv, IdsAreDigitsOnly) {
  const CsvTable t = CsvTable::parse("robot\n0\n18446744073709551615\n-7\n+3\n 3\n2.0\n18446744073709551616\n", "i.csv");
  EXPECT_EQ(t.id(0, 0), 0u);
  EXPECT_EQ(t.id(1, 0), 18446744073709551615ull);  // the largest seed a config may hold
  EXPECT_EQ(error_of([&] { t.id(2, 0); }), "i.csv:4: column 'robot': expected a non-negative integer, got \"-7\"");
  EXPECT_NE(error_of([&] { t.id(3, 0); }).find("i.csv:5: column 'robot': expected a non-negative integer"), std::string::npos);
  EXPECT_NE(error_of([&] { t.id(4, 0); }).find("i.csv:6: column 'robot': expected a non-negative integer"), std::string::npos);
  EXPECT_NE(error_of([&] { t.id(5, 0); }).find("i.csv:7: column 'robot': expected a non-negative integer"), std::string::npos);
  EXPECT_NE(error_of([&] { t.id(6, 0); }).find("i.csv:8: column 'robot': integer out of range"), std::string::npos);
  EXPECT_NE(error_of([] { CsvTable::parse("a,robot\n1,\n", "e.csv").id(0, 1); }).find("e.csv:2: column 'robot': empty cell"),
            std::string::npos);
  // integer() refuses a leading space as it does a trailing one
  EXPECT_NE(error_of([&] { t.integer(4, 0); }).find("i.csv:6: column 'robot': expected an integer"), std::string::npos);
}

TEST(Csv, AscendingColumnNamesTheRowThatGoesBack) {
  EXPECT_NO_THROW(CsvTable::parse("t\n0\n1\n1\n2.5\n", "a.csv").require_ascending(0));
  EXPECT_EQ(error_of([] { CsvTable::parse("t\n0\n2\n1.5\n3\n", "a.csv").require_ascending(0); }),
            "a.csv:4: column 't': 1.5 is before the previous row's 2 (the column must not go backwards)");
  EXPECT_NE(error_of([] { CsvTable::parse("t\n0\nnan\n", "a.csv").require_ascending(0); })
                .find("a.csv:3: column 't': expected a finite number"),
            std::string::npos);
}

TEST(Csv, BadHeadersAndLines) {
  EXPECT_NE(error_of([] { CsvTable::parse("", "e.csv"); }).find("e.csv: empty file"), std::string::npos);
  EXPECT_NE(error_of([] { CsvTable::parse("a,a\n1,2\n", "d.csv"); }).find("d.csv:1: header names column 'a' twice"),
            std::string::npos);
  EXPECT_NO_THROW(CsvTable::parse("a,a\n1,2\n", "d.csv", true));
  EXPECT_NE(error_of([] { CsvTable::parse("a,b\n1,2\n\n3,4\n", "b.csv"); }).find("b.csv:3: empty line"),
            std::string::npos);
  const CsvTable t = CsvTable::parse("a,b\n1,2\n", "h.csv");
  EXPECT_NE(error_of([&] { t.col("zz"); }).find("h.csv:1: no column 'zz'"), std::string::npos);
  EXPECT_NE(error_of([&] { t.require({"a", "x", "y"}); }).find("'x', 'y'"), std::string::npos);
}

TEST(Csv, MissingFileAndRoundTrip) {
  const std::string dir = testing::temp_dir("csv");
  const std::string e = error_of([&] { CsvTable::read(dir + "/nope.csv"); });
  EXPECT_NE(e.find(dir + "/nope.csv: cannot open"), std::string::npos) << e;
  write_csv(dir + "/w.csv", {"x", "label"}, {{"1.5", "a,b"}, {"", "plain"}});
  const CsvTable t = CsvTable::read(dir + "/w.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.str(0, 1), "a,b");
  EXPECT_FALSE(t.num_opt(1, 0).has_value());
}

TEST(Csv, BinaryAndNonUtf8BytesAreLocated) {
  const std::string nul = error_of([] { CsvTable::parse("a,b\n1,2\n3,\0x\n"s, "n.csv"); });
  EXPECT_EQ(nul, "n.csv:3: binary data (byte 0x00 at column 3, expected CSV text)");
  const std::string latin1 = error_of([] { CsvTable::parse("a,b\n1,caf\xe9\n", "l.csv"); });
  EXPECT_EQ(latin1, "l.csv:2: not UTF-8 text (byte 0xe9 at column 6, expected CSV text)");
  const std::string cut = error_of([] { CsvTable::parse("a,b\n1,\xc3", "c.csv"); });
  EXPECT_EQ(cut, "c.csv:2: file ends inside a UTF-8 character (truncated file?)");
  // tabs and UTF-8 text are fine
  const CsvTable t = CsvTable::parse("a,b\n\tx,caf\xc3\xa9 \xe2\x82\xac\n", "u.csv");
  EXPECT_EQ(t.str(0, 1), "caf\xc3\xa9 \xe2\x82\xac");
}

TEST(Csv, RecordLimitHoldsAtTheByte) {
  // a record of exactly kMaxCsvRecordBytes (its newline included) loads, one byte more does not
  const std::string cell(kMaxCsvRecordBytes - 1, 'x');
  EXPECT_EQ(CsvTable::parse("a\n" + cell + "\n", "ok.csv").str(0, 0).size(), cell.size());
  const std::string e = error_of([&] { CsvTable::parse("a\n" + cell + "x\n", "big.csv"); });
  EXPECT_EQ(e.rfind("big.csv:2: record longer than 1048576 bytes", 0), 0u) << e;
}

TEST(Csv, StreamedReadCarriesStateAcrossChunks) {
  // read() takes 64 KiB at a time: put a doubled quote, a CRLF and a UTF-8 character across the
  // chunk edges, and compare with parsing the same text whole
  const std::string dir = testing::temp_dir("chunks");
  std::string text = "a,b\n";
  for (int edge : {65536, 131072, 196608}) {
    const std::string row_start = "1,\"";
    text += row_start + std::string(size_t(edge) - text.size() - row_start.size() - 1, 'y') + "\"\"q\"\r\n";
    text += "2,\xc3\xa9\n";
  }
  testing::write_file(dir + "/c.csv", text);
  const CsvTable streamed = CsvTable::read(dir + "/c.csv"), whole = CsvTable::parse(text, dir + "/c.csv");
  ASSERT_EQ(streamed.rows(), whole.rows());
  for (size_t r = 0; r < whole.rows(); ++r)
    for (size_t c = 0; c < 2; ++c) EXPECT_EQ(streamed.str(r, c), whole.str(r, c)) << r << "," << c;
  EXPECT_EQ(whole.str(0, 1).substr(whole.str(0, 1).size() - 2), "\"q");
}

TEST(Csv, LargeFilesStillLoad) {
  // 300000 rows (about 8 MB), as a long batch's runs.csv or a long run's rounds.csv
  const std::string dir = testing::temp_dir("large");
  std::string text = "run_id,status,eta_prime\n";
  for (int i = 0; i < 300000; ++i) text += "run" + std::to_string(i) + ",ok," + std::to_string(i % 97) + ".5\n";
  testing::write_file(dir + "/big.csv", text);
  const CsvTable t = CsvTable::read(dir + "/big.csv");
  ASSERT_EQ(t.rows(), 300000u);
  EXPECT_EQ(t.str(299999, 0), "run299999");
  EXPECT_DOUBLE_EQ(t.num(299999, 2), 299999 % 97 + 0.5);
  EXPECT_EQ(t.line(299999), 300001);
}

TEST(Csv, FolderAndLongCellsInMessages) {
  const std::string dir = testing::temp_dir("folder");
  EXPECT_EQ(error_of([&] { CsvTable::read(dir); }), dir + ": cannot open file (it is a folder)");
  // a cell echoed in a message is cut, and its newline escaped: the message stays one line
  const CsvTable t = CsvTable::parse("a\n\"" + std::string(500, '7') + "\nz\"\n", "q.csv");
  const std::string e = error_of([&] { t.num(0, 0); });
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  EXPECT_NE(e.find("... (502 bytes)"), std::string::npos) << e;
}

}  // namespace
}  // namespace battswarm::analysis

namespace battswarm::analysis {
namespace {

// write_text_guarded: a path the user chose is written where nothing is, or over a file the caller
// accepts as its own, asked at the last moment; a user's file, a link or a folder there is kept.
TEST(GuardedWrite, PlacesNewReplacesOwnAndKeepsEverythingElse) {
  const std::string dir = testing::temp_dir("guarded");
  const auto ours = [](const std::string& p) { return testing::read_file(p).starts_with("# ours"); };
  const auto temporaries = [&] {
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.path().string().find(".tmp-") != std::string::npos;
    return n;
  };
  write_text_guarded(dir + "/new.md", "# ours 1\n", ours);
  EXPECT_EQ(testing::read_file(dir + "/new.md"), "# ours 1\n");
  write_text_guarded(dir + "/new.md", "# ours 2\n", ours);
  EXPECT_EQ(testing::read_file(dir + "/new.md"), "# ours 2\n");

  testing::write_file(dir + "/thesis.md", "my thesis\n");  // appeared after the caller's own check
  EXPECT_THROW(write_text_guarded(dir + "/thesis.md", "# ours\n", ours), OutputTaken);
  EXPECT_EQ(testing::read_file(dir + "/thesis.md"), "my thesis\n");

  // a link is never replaced, even to a file the caller would accept
  std::filesystem::create_symlink("new.md", dir + "/link.md");
  std::string msg;
  try {
    write_text_guarded(dir + "/link.md", "# ours 3\n", ours);
  } catch (const OutputTaken& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find(dir + "/link.md: appeared while writing and is not a regular file"), std::string::npos) << msg;
  EXPECT_TRUE(std::filesystem::is_symlink(dir + "/link.md"));
  EXPECT_EQ(testing::read_file(dir + "/new.md"), "# ours 2\n");

  std::filesystem::create_directory(dir + "/folder.md");
  EXPECT_THROW(write_text_guarded(dir + "/folder.md", "# ours\n", ours), OutputTaken);
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/folder.md"));
  EXPECT_EQ(temporaries(), 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace battswarm::analysis
