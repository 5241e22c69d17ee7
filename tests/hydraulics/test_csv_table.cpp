// io::CsvTable: header, '#' comments, columns by name, errors that name the file, line and column.
#include "core/errors.hpp"
#include "io/csv_table.hpp"

#include <catch2/catch.hpp>

using Catch::Matchers::Contains;
using wetdem::InputError;
using wetdem::io::CsvTable;

TEST_CASE("csv: header, comments anywhere, blank lines, CRLF, trimming", "[io][csv]") {
  const CsvTable t = CsvTable::parse("# provenance: made by hand\r\n"
                                     "\n"
                                     " head_cm , volumetric_water_content\r\n"
                                     "11,0.3722\r\n"
                                     "# a comment between rows\n"
                                     "  13 ,  0.3847  \n",
                                     "mem.csv");
  REQUIRE(t.columns() == std::vector<std::string>{"head_cm", "volumetric_water_content"});
  REQUIRE(t.rows() == 2);
  CHECK(t.comments() == std::vector<std::string>{"provenance: made by hand", "a comment between rows"});
  CHECK(t.line(0) == 4);
  CHECK(t.line(1) == 6); // line numbers count comments and blank lines
  CHECK(t.numbers("head_cm") == std::vector<double>{11.0, 13.0});
  CHECK(t.numbers("volumetric_water_content") == std::vector<double>{0.3722, 0.3847});
  CHECK(t.first_present({"suction_Pa", "head_cm"}) == "head_cm");
}

TEST_CASE("csv: quoted fields", "[io][csv]") {
  const CsvTable t = CsvTable::parse("name,\"note, with comma\"\n\"a \"\"b\"\"\",\"x,y\"\n", "q.csv");
  REQUIRE(t.columns() == std::vector<std::string>{"name", "note, with comma"});
  CHECK(t.cell(0, 0) == "a \"b\"");
  CHECK(t.cell(0, 1) == "x,y");
}

TEST_CASE("csv: errors name the file, the line and the column", "[io][csv]") {
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,2\n3,oops\n", "f.csv").numbers("b"),
                    Contains("f.csv:3: column 'b': 'oops' is not a finite number"));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,nan\n", "f.csv").numbers("b"), Contains("f.csv:2: column 'b'"));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,\n", "f.csv").numbers("b"), Contains("f.csv:2: column 'b': ''"));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,2,3\n", "f.csv"),
                    Contains("f.csv:2: 3 cells, the header has 2"));
  CHECK_THROWS_WITH(CsvTable::parse("a,a\n", "f.csv"),
                    Contains("f.csv:1: header names column 'a' more than once"));
  CHECK_THROWS_WITH(CsvTable::parse("a,\n", "f.csv"), Contains("f.csv:1: header column 2 has no name"));
  CHECK_THROWS_WITH(CsvTable::parse("# only a comment\n", "f.csv"), Contains("f.csv: no header"));
  CHECK_THROWS_WITH(CsvTable::parse("a\n\"open\n", "f.csv"), Contains("f.csv:2: unterminated quoted field"));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,2\n", "f.csv").numbers("c"),
                    Contains("no column 'c' (columns: a, b)"));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n", "f.csv").first_present({"suction_Pa", "head_cm"}),
                    Contains("needs one of the columns suction_Pa, head_cm (columns: a, b)"));
  CHECK_THROWS_AS(CsvTable::read("/nonexistent/dir/none.csv"), InputError);
  CHECK_THROWS_WITH(CsvTable::read("/nonexistent/dir/none.csv"),
                    Contains("/nonexistent/dir/none.csv: cannot open"));
}

TEST_CASE("csv: a header without rows is an empty table", "[io][csv]") {
  const CsvTable t = CsvTable::parse("x,y\n", "e.csv");
  CHECK(t.rows() == 0);
  CHECK(t.numbers("x").empty());
}
