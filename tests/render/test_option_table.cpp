// The shared option layer (tools/common/option_table.hpp, option_help.hpp):
// the value kinds, the table made from rows and the help lines made from
// the same rows.
#include <catch2/catch.hpp>

#include "option_help.hpp"
#include "tool_version.hpp"

using namespace mrt::tools;

namespace {
struct Inner {
  double gain = 0;
};
struct Opts {
  int count = 0;
  double ratio = 0;
  char mode = 0;
  std::vector<std::string> names;
  std::vector<int> sizes;
  Inner inner;
  bool count_given = false;
  std::vector<std::string> seen;
};

std::vector<OptionRow<Opts>> rows() {
  return {
      help_paragraph<Opts>("Options:\n"),
      option_row<Opts>({"--count", "--n"}, "N", "how many, {range}",
                       noting_given(&Opts::count_given, integer_option(&Opts::count, -3, 12, "a count"))),
      option_row<Opts>({"--ratio"}, "R", "a share", ranged_number_option(&Opts::ratio, 0.5, 2.5, "a ratio")),
      option_row<Opts>({"--mode"}, "M", "the mode {range}", choice_option<Opts, char>(&Opts::mode, {{"fast", 'f'}, {"slow", 's'}})),
      option_row<Opts>({"--name"}, "S", "repeatable", repeated_text_option(&Opts::names, "a name")),
      option_row<Opts>({"--sizes"}, "A,B", "sizes",
                       list_option<Opts, int>(&Opts::sizes,
                                              [](const std::string& v, int& out) -> std::string {
                                                if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos)
                                                  return "'" + v + "' is not a size";
                                                out = std::stoi(v);
                                                return "";
                                              },
                                              "sizes")),
      option_row<Opts>({"--gain"}, "G", "inner gain, {range}",
                       part_option(&Opts::inner, ranged_number_option(&Inner::gain, 0, 16, "a gain"))),
  };
}

ParseOutcome parse(std::vector<std::string> args, Opts& o, std::string& error) {
  std::vector<std::string> inputs;
  return parse_with_table(args, table_of(rows(), &Opts::seen), o, inputs, error);
}
}  // namespace

TEST_CASE("option rows: values, aliases, repeats, lists and parts", "[options]") {
  Opts o;
  std::string error;
  REQUIRE(parse({"--n", "-3", "--ratio=2.5", "--mode", "slow", "--name", "a", "--name", "b", "--sizes", "4,8,16",
                 "--gain", "1.5"},
                o, error) == ParseOutcome::kRun);
  CHECK(o.count == -3);
  CHECK(o.count_given);
  CHECK(o.ratio == 2.5);
  CHECK(o.mode == 's');
  CHECK(o.names == std::vector<std::string>{"a", "b"});
  CHECK(o.sizes == std::vector<int>{4, 8, 16});
  CHECK(o.inner.gain == 1.5);
  CHECK(o.seen == std::vector<std::string>{"--count", "--ratio", "--mode", "--name", "--name", "--sizes", "--gain"});
}

TEST_CASE("option rows: each bad value names the option, the value and the range", "[options]") {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--count", "13"}, "--count '13': expects a count in -3..12"},
      {{"--count", "1.5"}, "--count '1.5': expects a count in -3..12"},
      {{"--count", "99999999999999999999"}, "--count '99999999999999999999': expects a count in -3..12"},
      {{"--ratio", "0.4"}, "--ratio '0.4': expects a ratio in 0.5..2.5"},
      {{"--mode", "medium"}, "--mode 'medium': expects 'fast' or 'slow'"},
      {{"--name", ""}, "--name '': expects a name"},
      {{"--sizes", "4,x"}, "--sizes '4,x': 'x' is not a size"},
      {{"--sizes", ""}, "--sizes '': expects sizes"},
      {{"--gain", "17"}, "--gain '17': expects a gain in 0..16"},
  };
  for (const auto& [args, expected] : cases) {
    Opts o;
    std::string error;
    CHECK(parse(args, o, error) == ParseOutcome::kError);
    CHECK(error == expected);
    CHECK_FALSE(o.count_given);
    CHECK(o.seen.empty());
  }
}

TEST_CASE("option rows: the help prints each range from its check, aliases and wrapping", "[options]") {
  const std::string h = help_of(rows());
  CHECK_THAT(h, Catch::StartsWith("Options:\n  --count, --n N        how many, -3..12\n"));
  CHECK_THAT(h, Catch::Contains("  --ratio R             a share (0.5..2.5)\n"));
  CHECK_THAT(h, Catch::Contains("the mode fast|slow"));
  CHECK_THAT(h, Catch::Contains("inner gain, 0..16"));
  for (size_t start = 0, end; (end = h.find('\n', start)) != std::string::npos; start = end + 1)
    CHECK(end - start <= 80);
  CHECK(range_text(0, 1099511627776.0) == "0..1099511627776");
  CHECK(range_text(1e-6, 0.15) == "1e-06..0.15");
}

TEST_CASE("the version line names the tool, its version and the library's", "[options]") {
  const std::string v = version_line("mrt-x");
  CHECK(v == std::string("mrt-x ") + MRT_VERSION_STRING + " (libmrt " + mrt_version_string() + ")\n");
}
