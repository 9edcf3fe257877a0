// Golden-output regression tests (tests/regression/README.md): every case of
// tests/regression/cases.txt is one Catch2 test case, "regression: NAME" [regression], that runs
// the built pdamp on the case's deck into a fresh folder and compares history.csv and energy.csv
// with tests/regression/goldens/NAME/: the same header, the same number of rows and fields, and
// every value within kRelativeTolerance of its column's scale (the largest |golden| in it).
//
// The cases are registered when the test binary starts, from cases.txt, so that the list lives in
// one place (scripts/regenerate_goldens.sh reads the same file); a new line there shows in ctest
// once unit_tests is rebuilt (catch_discover_tests lists the tests after each link).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/run_binary.h"
#include "support/temp_deck.h"

namespace {

namespace fs = std::filesystem;

/// |actual - golden| <= kRelativeTolerance * max over the column of |golden| (0 for a column of
/// zeros, which must then stay zero). Runs on the same machine and compiler reproduce bit for
/// bit, so this only forgives differences far below any change a refactor could make on purpose.
constexpr double kRelativeTolerance = 1e-9;
/// Mismatches listed per file before the rest are only counted.
constexpr int kMaxListed = 20;

const char* const kGoldenFiles[] = {"history.csv", "energy.csv"};

struct RegressionCase {
  std::string name, deck;
  std::vector<std::string> defines;  // NAME=VALUE, each passed as -D NAME=VALUE
  int line = 0;
};

fs::path regression_dir() { return fs::path(PDAMP_SOURCE_DIR) / "tests" / "regression"; }
fs::path cases_file() { return regression_dir() / "cases.txt"; }
fs::path golden_dir(const std::string& name) { return regression_dir() / "goldens" / name; }

std::vector<std::string> split_whitespace(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

/// The cases of cases.txt: `NAME DECK [-D NAME=VALUE]...`, # comments and blank lines skipped.
/// The same rules as scripts/regenerate_goldens.sh; a malformed line throws, naming it.
std::vector<RegressionCase> read_cases() {
  std::ifstream in(cases_file());
  if (!in) throw std::runtime_error("cannot open " + cases_file().string());
  static const std::regex name_re("[A-Za-z0-9_.-]+");
  static const std::regex define_re("[A-Za-z_][A-Za-z0-9_]*=.+");
  std::vector<RegressionCase> cases;
  std::set<std::string> names;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto words = split_whitespace(line);
    if (words.empty() || words[0][0] == '#') continue;
    const std::string where = "cases.txt:" + std::to_string(line_no) + ": ";
    if (words.size() < 2) throw std::runtime_error(where + "needs NAME and DECK: '" + line + "'");
    RegressionCase c;
    c.name = words[0];
    c.deck = words[1];
    c.line = line_no;
    if (!std::regex_match(c.name, name_re))
      throw std::runtime_error(where + "case name '" + c.name + "' may hold only letters, digits, _ - .");
    if (!names.insert(c.name).second) throw std::runtime_error(where + "case '" + c.name + "' given twice");
    for (std::size_t i = 2; i < words.size(); i += 2) {
      if (words[i] != "-D" || i + 1 >= words.size() || !std::regex_match(words[i + 1], define_re))
        throw std::runtime_error(where + "case '" + c.name + "': arguments must be '-D NAME=VALUE' pairs");
      c.defines.push_back(words[i + 1]);
    }
    cases.push_back(c);
  }
  return cases;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char ch : s) {
    if (ch == '\'')
      q += "'\\''";
    else
      q += ch;
  }
  return q + "'";
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

Csv parse_csv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  bool first = true;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (first) {
      csv.header = split_commas(line);
      first = false;
    } else {
      csv.rows.push_back(split_commas(line));
    }
  }
  // A final empty line (a file ending in "\n\n") is not a row.
  while (!csv.rows.empty() && csv.rows.back().size() == 1 && csv.rows.back()[0].empty()) csv.rows.pop_back();
  return csv;
}

/// The whole field as a number (strtod: also inf and nan), or false.
bool to_number(const std::string& field, double& value) {
  if (field.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size();
}

/// The shortest %g text that reads back as v (at most 17 digits), as the CSV writers print.
std::string number_text(double v) {
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string join_header(const std::vector<std::string>& h) {
  std::string s;
  for (std::size_t i = 0; i < h.size(); ++i) s += (i ? "," : "") + h[i];
  return s;
}

/// Every difference between `actual` and `golden` beyond the tolerance, as lines naming the
/// case, file, column, row and both values; empty when they agree.
std::vector<std::string> compare_csv(const std::string& case_name, const std::string& file, const Csv& golden,
                                     const Csv& actual) {
  const std::string where = "case " + case_name + ", " + file + ": ";
  if (actual.header != golden.header)
    return {where + "header differs:\n    golden: " + join_header(golden.header) +
            "\n    actual: " + join_header(actual.header)};
  std::vector<std::string> out;
  if (actual.rows.size() != golden.rows.size())
    out.push_back(where + "row count differs: golden " + std::to_string(golden.rows.size()) + ", actual " +
                  std::to_string(actual.rows.size()));

  // Column scales from the golden: the largest finite |value| in each column.
  const std::size_t n_cols = golden.header.size();
  std::vector<double> scale(n_cols, 0.0);
  for (const auto& row : golden.rows)
    for (std::size_t j = 0; j < std::min(n_cols, row.size()); ++j) {
      double v = 0;
      if (to_number(row[j], v) && std::isfinite(v)) scale[j] = std::max(scale[j], std::fabs(v));
    }

  long mismatches = 0;
  auto report = [&](const std::string& text) {
    if (++mismatches <= kMaxListed) out.push_back(where + text);
  };
  const std::size_t n_rows = std::min(actual.rows.size(), golden.rows.size());
  for (std::size_t i = 0; i < n_rows; ++i) {
    const auto& g = golden.rows[i];
    const auto& a = actual.rows[i];
    // Data row i + 1 is line i + 2 of the file (the header is line 1); t is column 1.
    const std::string row_text = "row " + std::to_string(i + 1) + " (line " + std::to_string(i + 2) + ", " +
                                 golden.header[0] + " = " + (g.empty() ? std::string("?") : g[0]) + ")";
    if (a.size() != g.size()) {
      report(row_text + ": " + std::to_string(a.size()) + " fields, golden " + std::to_string(g.size()));
      continue;
    }
    for (std::size_t j = 0; j < g.size(); ++j) {
      const std::string column = j < n_cols ? golden.header[j] : "#" + std::to_string(j + 1);
      double gv = 0, av = 0;
      const bool g_num = to_number(g[j], gv), a_num = to_number(a[j], av);
      if (!g_num || !a_num) {
        if (a[j] != g[j])
          report("column " + column + ", " + row_text + ": golden '" + g[j] + "', actual '" + a[j] + "'");
        continue;
      }
      if (gv == av || (std::isnan(gv) && std::isnan(av))) continue;
      const double tolerance = kRelativeTolerance * (j < n_cols ? scale[j] : 0.0);
      const double diff = std::fabs(av - gv);
      if (!(diff <= tolerance))
        report("column " + column + ", " + row_text + ": golden " + number_text(gv) + ", actual " + number_text(av) +
               ", |diff| " + number_text(diff) + " > tolerance " + number_text(tolerance));
    }
  }
  if (mismatches > kMaxListed)
    out.push_back(where + "... and " + std::to_string(mismatches - kMaxListed) + " more values beyond the tolerance (" +
                  std::to_string(mismatches) + " in all)");
  return out;
}

void run_case(const RegressionCase& c) {
  pdamp::test::TempDir scratch;
  const fs::path out = scratch.path() / "out";
  std::string arguments =
      "run " + shell_quote((fs::path(PDAMP_SOURCE_DIR) / c.deck).string()) + " -o " + shell_quote(out.string());
  for (const auto& d : c.defines) arguments += " -D " + shell_quote(d);
  INFO("case " << c.name << " (cases.txt line " << c.line << "): pdamp " << arguments);
  const auto r = pdamp::test::run_pdamp(arguments, scratch.path());
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);

  for (const char* file : kGoldenFiles) {
    const fs::path golden = golden_dir(c.name) / file, actual = out / file;
    INFO("golden " << golden.string());
    REQUIRE(fs::exists(golden));
    REQUIRE(fs::exists(actual));
    const auto lines =
        compare_csv(c.name, file, parse_csv(pdamp::test::read_file(golden)), parse_csv(pdamp::test::read_file(actual)));
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    if (!lines.empty()) FAIL_CHECK(text);
  }
}

/// One registered test case per line of cases.txt.
class CaseInvoker : public Catch::ITestInvoker {
 public:
  explicit CaseInvoker(RegressionCase c) : case_(std::move(c)) {}
  void invoke() const override { run_case(case_); }

 private:
  RegressionCase case_;
};

/// Stands in for the cases when cases.txt cannot be read: a test that fails and says why.
class BrokenCasesInvoker : public Catch::ITestInvoker {
 public:
  explicit BrokenCasesInvoker(std::string why) : why_(std::move(why)) {}
  void invoke() const override { FAIL(why_); }

 private:
  std::string why_;
};

struct RegisterCases {
  RegisterCases() {
    std::vector<RegressionCase> cases;
    try {
      cases = read_cases();
    } catch (const std::exception& e) {
      Catch::AutoReg(new BrokenCasesInvoker(e.what()), CATCH_INTERNAL_LINEINFO, Catch::StringRef(),
                     Catch::NameAndTags{"regression: reading cases.txt", "[regression]"});
      return;
    }
    for (const auto& c : cases) {
      const std::string name = "regression: " + c.name;
      Catch::AutoReg(new CaseInvoker(c), CATCH_INTERNAL_LINEINFO, Catch::StringRef(),
                     Catch::NameAndTags{name.c_str(), "[regression]"});
    }
  }
};
const RegisterCases register_cases;

}  // namespace

TEST_CASE("regression: every case has its goldens and every golden folder a case", "[regression]") {
  const auto cases = read_cases();
  CHECK(!cases.empty());
  std::set<std::string> names;
  for (const auto& c : cases) {
    INFO("case " << c.name << " (cases.txt line " << c.line << ")");
    names.insert(c.name);
    CHECK(fs::is_regular_file(fs::path(PDAMP_SOURCE_DIR) / c.deck));
    for (const char* file : kGoldenFiles) CHECK(fs::is_regular_file(golden_dir(c.name) / file));
  }
  for (const auto& entry : fs::directory_iterator(regression_dir() / "goldens")) {
    INFO("goldens/" << entry.path().filename().string() << " is not a case in cases.txt");
    CHECK(names.count(entry.path().filename().string()) == 1);
  }
}

TEST_CASE("regression: the comparison reports case, file, column, row and both values", "[regression]") {
  const Csv golden = parse_csv("t,x,y\n0,1,0\n1,2,0\n2,4,-0\n");
  SECTION("identical and within tolerance") {
    CHECK(compare_csv("c", "f.csv", golden, golden).empty());
    CHECK(compare_csv("c", "f.csv", golden, parse_csv("t,x,y\n0,1,0\n1,2.000000001,0\n2,4,0\n")).empty());
  }
  SECTION("beyond tolerance") {
    const auto lines = compare_csv("c", "f.csv", golden, parse_csv("t,x,y\n0,1,0\n1,2.00000001,0\n2,4,1e-300\n"));
    REQUIRE(lines.size() == 2);
    CHECK(lines[0].find("case c, f.csv: column x, row 2 (line 3, t = 1)") == 0);
    CHECK(lines[0].find("golden 2, actual 2.00000001") != std::string::npos);
    CHECK(lines[1].find("column y, row 3") != std::string::npos);  // a zero column must stay zero
  }
  SECTION("header and row count") {
    CHECK(compare_csv("c", "f.csv", golden, parse_csv("t,x,z\n0,1,0\n1,2,0\n2,4,0\n")).size() == 1);
    const auto lines = compare_csv("c", "f.csv", golden, parse_csv("t,x,y\n0,1,0\n1,2,0\n"));
    REQUIRE(lines.size() == 1);
    CHECK(lines[0].find("row count differs: golden 3, actual 2") != std::string::npos);
  }
}
