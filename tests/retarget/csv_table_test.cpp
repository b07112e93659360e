#include "retarget/study/csv_table.h"

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace rt = jt::retarget;

TEST(CsvTable, ParsesQuotedFieldsAndCrLf) {
  const auto t =
      rt::CsvTable::parse("name,value\r\n\"a, b\",1.5\r\n\"say \"\"hi\"\"\",-2\r\n\r\n", "mem.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.cell(0, 0), "a, b");
  EXPECT_EQ(t.cell(1, 0), "say \"hi\"");
  EXPECT_EQ(t.number(1, t.column("value")), -2.0);
}

TEST(CsvTable, RowsKeepTheirLineAndBlanksAroundQuotesAreDropped) {
  const auto t = rt::CsvTable::parse("\nname,value\n\n  \"a\"  ,1\n\"multi\nline\",2\nlast,3\n", "mem.csv");
  EXPECT_EQ(t.header_line(), 2u);
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.cell(0, 0), "a");
  EXPECT_EQ(t.line(0), 4u);
  EXPECT_EQ(t.line(1), 5u);
  EXPECT_EQ(t.line(2), 7u);
  try {
    rt::CsvTable::parse("name,value\n\"a\"b,1\n", "mem.csv");
    FAIL() << "text after a closing quote was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "mem.csv: line 2: text after a quoted field");
  }
}

TEST(CsvTable, ErrorsNameTheFileAndPlace) {
  try {
    rt::CsvTable::parse("a,b\n1,2\n3\n", "bad.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "bad.csv: line 3: 1 fields, the header has 2");
  }
  const auto t = rt::CsvTable::parse("a,b\n1,x\n", "t.csv");
  EXPECT_THROW(t.column("c"), std::runtime_error);
  try {
    t.number(0, 1);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "t.csv: data row 1, column 'b': 'x' is not a number");
  }
  EXPECT_THROW(rt::CsvTable::read("/nonexistent/x.csv"), std::runtime_error);
  EXPECT_THROW(rt::CsvTable::parse("", "empty.csv"), std::runtime_error);
  EXPECT_THROW(rt::CsvTable::parse("a\n\"open\n", "q.csv"), std::runtime_error);
}

TEST(CsvTable, FiltersAndGroups) {
  const auto t = rt::CsvTable::parse("k,g,v\na,x,1\nb,y,2\na,y,3\nc,x,4\n", "t.csv");
  EXPECT_EQ(rt::select_rows(t, {rt::RowFilter::parse("k=a,c")}), (std::vector<std::size_t>{0, 2, 3}));
  EXPECT_EQ(rt::select_rows(t, {rt::RowFilter::parse("k!=a"), rt::RowFilter::parse("g=x")}),
            (std::vector<std::size_t>{3}));
  EXPECT_THROW(rt::RowFilter::parse("novalue"), std::invalid_argument);
  const auto groups = rt::group_rows(t, rt::select_rows(t, {}), {"g"});
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].key[0].second, "x");
  EXPECT_EQ(groups[0].rows, (std::vector<std::size_t>{0, 3}));
  EXPECT_EQ(groups[1].rows, (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(rt::group_rows(t, {0, 1, 2, 3}, {}).size(), 1u);
}
