// The CSV reader: good files parse; malformed and truncated ones name the file, line and column.
#include "analysis/csv.h"

#include <gtest/gtest.h>

#include "tests/analysis/synth.h"

namespace battswarm::analysis {
namespace {

using testing::error_of;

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

}  // namespace
}  // namespace battswarm::analysis
