// The harness's CSV reader and the reference reader: provenance required, NaN/inf/empty cells rejected.
#include "core/errors.hpp"
#include "csv.hpp"
#include "reference.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace wetdem::verification;
using Catch::Matchers::Contains;
using wetdem::InputError;

TEST_CASE("csv: comments, header, rows and numbers by column name", "[verification][csv]") {
  const CsvTable t =
      parse_csv("# kind: paper\n#no space\n\na, b ,c\n1,2.5,x\n# late comment\n-3e-2, nan ,inf\n", "t.csv");
  CHECK(t.comments == std::vector<std::string>{"kind: paper", "no space", "late comment"});
  CHECK(t.columns == std::vector<std::string>{"a", "b", "c"});
  REQUIRE(t.rows.size() == 2);
  CHECK(t.row_lines == std::vector<std::size_t>{5, 7});
  CHECK(t.numbers("a") == std::vector<double>{1.0, -0.03});
  CHECK(std::isnan(t.number(1, 1)));
  CHECK(std::isinf(t.number(1, 2)));
  CHECK_THROWS_WITH(t.number(0, 2),
                    Contains("t.csv:5") && Contains("column 'c'") && Contains("'x' is not a number"));
  CHECK_THROWS_WITH(t.column("d"), Contains("no column 'd'") && Contains("a, b, c"));
}

TEST_CASE("csv: malformed tables name file and line", "[verification][csv]") {
  CHECK_THROWS_WITH(parse_csv("a,b\n1,2\n3\n", "m.csv"),
                    Contains("m.csv:3") && Contains("1 cells, the header has 2"));
  CHECK_THROWS_WITH(parse_csv("a,a\n", "m.csv"), Contains("m.csv:1") && Contains("header names column 'a' more than once"));
  CHECK_THROWS_WITH(parse_csv("a,,b\n", "m.csv"), Contains("column 2 has no name"));
  CHECK_THROWS_WITH(parse_csv("# only comments\n", "m.csv"), Contains("no header"));
  CHECK_THROWS_AS(read_csv("/nonexistent/file.csv"), InputError);
}

TEST_CASE("csv: numbers round-trip through the writer", "[verification][csv]") {
  // format_number is the shortest round-trip form: parsing it back gives the same double, bit for bit.
  for (double v : {0.1, 1.0 / 3.0, 1e-300, 6.02214076e23, -2.5e-5, 514.7737367038065}) {
    CsvTable t;
    t.columns = {"v"};
    t.rows = {{format_number(v)}};
    CHECK(parse_csv(to_csv_text(t), "").number(0, 0) == v);
  }
  CHECK(format_number(std::nan("")) == "nan");
  CsvTable bad;
  bad.columns = {"a,b"};
  CHECK_THROWS_WITH(to_csv_text(bad), Contains("comma"));
}

namespace {
const char* paper_header = "# kind: paper\n# source: Wang & Li (2015)\n# section: 4.3\n";
}

TEST_CASE("reference: provenance is parsed and exposed", "[verification][reference]") {
  const Reference r = parse_reference(
      std::string(paper_header) + "# a free line without key\n# Quote: \"x: y\"\nd,s\n5e-4,100\n", "p.csv");
  CHECK(r.provenance.kind == ReferenceKind::paper);
  CHECK(r.provenance.field("section") == "4.3");
  CHECK(r.provenance.field("quote") == "\"x: y\"");
  CHECK_THAT(r.provenance.summary(), Contains("paper") && Contains("Wang & Li (2015)") && Contains("4.3"));
  CHECK_FALSE(is_regenerable(ReferenceKind::paper));
  CHECK(is_regenerable(ReferenceKind::golden));
}

TEST_CASE("reference: NaN, infinite and empty cells are errors", "[verification][reference]") {
  const std::string h = paper_header;
  CHECK_THROWS_WITH(parse_reference(h + "d,s\n1,2\n2,NaN\n", "n.csv"),
                    Contains("n.csv:6") && Contains("column 's'") && Contains("NaN"));
  CHECK_THROWS_WITH(parse_reference(h + "d,s\n1,nan\n", "n.csv"), Contains("NaN"));
  CHECK_THROWS_WITH(parse_reference(h + "d,s\n1,-inf\n", "n.csv"), Contains("infinite"));
  CHECK_THROWS_WITH(parse_reference(h + "d,s\n1,\n", "n.csv"), Contains("empty cell"));
  CHECK_THROWS_WITH(parse_reference(h + "d,s\n", "n.csv"), Contains("no rows"));
}

TEST_CASE("reference: missing or incomplete provenance is an error", "[verification][reference]") {
  CHECK_THROWS_WITH(parse_reference("d,s\n1,2\n", "r.csv"), Contains("r.csv") && Contains("kind"));
  CHECK_THROWS_WITH(parse_reference("# kind: guess\n# source: x\nd\n1\n", "r.csv"),
                    Contains("'guess'") && Contains("golden"));
  CHECK_THROWS_WITH(parse_reference("# kind: paper\nd\n1\n", "r.csv"), Contains("source"));
  CHECK_THROWS_WITH(parse_reference("# kind: paper\n# source: x\nd\n1\n", "r.csv"), Contains("section"));
  CHECK_THROWS_WITH(parse_reference("# kind: closed-form\n# source: x\nd\n1\n", "r.csv"),
                    Contains("command"));
  CHECK_THROWS_WITH(parse_reference("# kind: data\n# source: x\nd\n1\n", "r.csv"), Contains("citation"));
  CHECK_THROWS_WITH(
      parse_reference("# kind: golden\n# source: x\n# command: c\n# version: 1\nd\n1\n", "r.csv"),
      Contains("date"));
}
