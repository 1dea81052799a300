// CsvTable: line numbers of parsed rows and the refusal of NaN / infinite cells with file, line and column.
#include <gtest/gtest.h>

#include <string>

#include "bioloco/io/CsvTable.h"
#include "bioloco/io/InputError.h"

namespace bioloco {
namespace {

std::string errorOf(const CsvTable& t) {
  try {
    t.requireFinite();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, RowsKnowTheirLinesBlankLinesIncluded) {
  const CsvTable t = CsvTable::parse("a,b\n1,2\n\n3,4\n", "in.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.lineOf(0), 2u);
  EXPECT_EQ(t.lineOf(1), 4u);
  EXPECT_EQ(t.source(), "in.csv");
  EXPECT_EQ(t.where(1, 1), "in.csv:4: column 'b'");
  CsvTable built({"x"});
  built.addRow({1.0});
  EXPECT_EQ(built.lineOf(0), 2u);  // as toString() would write it
  EXPECT_EQ(built.where(0, 0), "row 1: column 'x'");
}

TEST(CsvTable, RequireFiniteNamesFileLineAndColumnOfTheFirstNanOrInf) {
  EXPECT_EQ(errorOf(CsvTable::parse("a,b\n1,2\n3,4\n", "ok.csv")), "");
  // std::stod reads nan and inf, so they parse; requireFinite refuses them.
  const std::string nan = errorOf(CsvTable::parse("a,b\n1,2\n\n3,nan\n-inf,5\n", "ts.csv"));
  EXPECT_EQ(nan.rfind("ts.csv:4: column 'b': non-finite value nan (data row 2)", 0), 0u) << nan;
  const std::string inf = errorOf(CsvTable::parse("a,b\n1,2\n-inf,5\n", "ts.csv"));
  EXPECT_EQ(inf.rfind("ts.csv:3: column 'a': non-finite value -inf", 0), 0u) << inf;
  CsvTable built({"x", "y"});
  built.addRow({1.0, 1.0 / 0.0});
  EXPECT_EQ(errorOf(built).rfind("row 1: column 'y': non-finite value inf", 0), 0u) << errorOf(built);
}

}  // namespace
}  // namespace bioloco
