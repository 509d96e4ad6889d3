// The generic parts of tools/common/option_table.hpp that a tool's option
// list is built from (ranges, choices, nested parts, aliases, the help
// listing) and the shared tracker options of tools/common/tracker_options.
#include <catch2/catch.hpp>

#include "option_help.hpp"
#include "tracker_options.hpp"

using namespace mrt::tools;

namespace {

struct Inner {
  int count = 0;
  double rate = 0;
};

struct Opts {
  Inner inner;
  int mode = 0;
  bool on = true;
  std::string name;
};

OptionList<Opts> sample_list() {
  OptionList<Opts> l;
  l.text("Section:\n");
  OptionList<Inner> part;
  part.add("--count", "N", integer_in(&Inner::count, {1, 8}, "expects a count in {range}"), "how many, {range} [1]",
           {"--n"});
  part.add("--rate", "HZ", real_in(&Inner::rate, NumberRange{0, 1e8, true}, "expects a rate, {range}"),
           "a rate in Hz\nof {range}");
  l.add_nested(&Opts::inner, part);
  l.add("--mode", "M", choice_option(&Opts::mode, {{"slow", 1}, {"fast", 2}, {"off", 3}}), "slow, fast or off");
  l.add_switch("--off", set_option(&Opts::on, false), "switch it off");
  l.add("--a-very-long-option-name", "VALUE", text_option(&Opts::name, "a name"), "long");
  l.add("--hidden", "", text_option(&Opts::name, "a name"), "");  // described by the text below
  l.text("  --hidden X            described here\n");
  return l;
}

ParseOutcome parse(const std::vector<std::string>& args, Opts& o, std::vector<std::string>& in, std::string& error) {
  return parse_with_table(args, sample_list().table(), o, in, error);
}

}  // namespace

TEST_CASE("number ranges: closed, open at the low end, printed as the check reads them", "[options][table]") {
  const NumberRange closed{1, 8};
  CHECK(closed.text() == "1..8");
  CHECK(closed.contains(1));
  CHECK(closed.contains(8));
  CHECK_FALSE(closed.contains(0.999));
  CHECK_FALSE(closed.contains(8.001));
  const NumberRange open{0, 100000, true};
  CHECK(open.text() == "> 0 and <= 100000");
  CHECK_FALSE(open.contains(0));
  CHECK(open.contains(1e-9));
  CHECK(NumberRange{65536, 1 << 30}.text() == "65536..1073741824");  // no 1.07374e+09
  CHECK(NumberRange{0.1, 1e8}.text() == "0.1..100000000");
  CHECK(with_range("a {range}, b {range}", "1..2") == "a 1..2, b 1..2");
  CHECK(with_range("nothing to fill", "1..2") == "nothing to fill");
}

TEST_CASE("integer_in, real_in: strict numbers in the range, the range in the message", "[options][table]") {
  Inner in;
  const auto count = integer_in(&Inner::count, {1, 8}, "expects a count in {range}");
  CHECK(count.range == "1..8");
  CHECK(count.takes_value);
  CHECK(count.handle("1", in).empty());
  CHECK(in.count == 1);
  CHECK(count.handle("8", in).empty());
  CHECK(in.count == 8);
  for (const char* bad : {"0", "9", "", "3x", "3.5", "1e1", "-1", "99999999999999999999"}) {
    INFO(bad);
    CHECK(count.handle(bad, in) == "expects a count in 1..8");
  }
  CHECK(in.count == 8);  // a refused value leaves the field alone

  const auto rate = real_in(&Inner::rate, NumberRange{0, 1e8, true}, "expects a rate, {range}");
  CHECK(rate.handle("0.5", in).empty());
  CHECK(in.rate == 0.5);
  CHECK(rate.handle("1e8", in).empty());
  for (const char* bad : {"0", "-1", "nan", "inf", "1e9", "fast", ""}) {
    INFO(bad);
    CHECK(rate.handle(bad, in) == "expects a rate, > 0 and <= 100000000");
  }
  CHECK(in.rate == 1e8);
}

TEST_CASE("choice_option and set_option", "[options][table]") {
  Opts o;
  const auto mode = choice_option(&Opts::mode, {{"slow", 1}, {"fast", 2}, {"off", 3}});
  CHECK(mode.handle("fast", o).empty());
  CHECK(o.mode == 2);
  CHECK(mode.handle("FAST", o) == "expects 'slow', 'fast' or 'off'");
  CHECK(choice_option(&Opts::mode, {{"a", 1}, {"b", 2}}).handle("c", o) == "expects 'a' or 'b'");
  CHECK(o.mode == 2);
  const auto off = set_option(&Opts::on, false);
  CHECK_FALSE(off.takes_value);
  CHECK(off.handle("", o).empty());
  CHECK_FALSE(o.on);
}

TEST_CASE("an option list gives the parse table: nested parts, aliases, hidden entries", "[options][table]") {
  Opts o;
  std::vector<std::string> in;
  std::string error;
  REQUIRE(parse({"--count", "3", "--rate=2.5", "--mode", "off", "--off", "--hidden", "h", "x"}, o, in, error) ==
          ParseOutcome::kRun);
  CHECK(o.inner.count == 3);  // written through the member pointer
  CHECK(o.inner.rate == 2.5);
  CHECK(o.mode == 3);
  CHECK_FALSE(o.on);
  CHECK(o.name == "h");
  CHECK(in == std::vector<std::string>{"x"});
  REQUIRE(parse({"--n", "7"}, o, in, error) == ParseOutcome::kRun);  // the alias, same handler
  CHECK(o.inner.count == 7);
  CHECK(parse({"--n", "9"}, o, in, error) == ParseOutcome::kError);
  CHECK(error == "--n '9': expects a count in 1..8");
  CHECK(parse({"--count=0"}, o, in, error) == ParseOutcome::kError);
  CHECK(error == "--count '0': expects a count in 1..8");
  CHECK(parse({"--mode", "on"}, o, in, error) == ParseOutcome::kError);
  CHECK(error == "--mode 'on': expects 'slow', 'fast' or 'off'");
  CHECK(parse({"--off=1"}, o, in, error) == ParseOutcome::kError);
  CHECK(error == "--off takes no value");
  CHECK(parse({"--bogus"}, o, in, error) == ParseOutcome::kError);
  CHECK(error == "unknown option '--bogus'");
  CHECK(parse({"--count"}, o, in, error) == ParseOutcome::kError);
  CHECK(error == "--count needs a value");
  CHECK(parse({"--mode", "x", "-h"}, o, in, error) == ParseOutcome::kError);  // in order: the bad value first
  CHECK(parse({"-h", "--mode", "x"}, o, in, error) == ParseOutcome::kHelp);
  CHECK(parse({"--version"}, o, in, error) == ParseOutcome::kVersion);
}

TEST_CASE("an option list's help: column 24, ranges filled in, aliases with the name, texts in order", "[options][table]") {
  const std::string h = sample_list().help_text();
  CHECK(h ==
        "Section:\n"
        "  --count, --n N        how many, 1..8 [1]\n"
        "  --rate HZ             a rate in Hz\n"
        "                        of > 0 and <= 100000000\n"
        "  --mode M              slow, fast or off (slow|fast|off)\n"
        "  --off                 switch it off\n"
        "  --a-very-long-option-name VALUE  long\n"
        "  --hidden X            described here\n");
}

TEST_CASE("the shared tracker options: every range in its help line, checks as mrt-replay's", "[options][table]") {
  const OptionList<TrackerOptions> list = tracker_option_list();
  const std::string h = list.help_text();
  int ranged = 0;
  for (const auto& row : list.rows()) {
    if (row.names.empty()) continue;
    const std::string& name = row.names.front();
    INFO(name);
    CHECK_THAT(h, Catch::Contains("  " + name));
    if (row.range.empty()) continue;
    ++ranged;
    // The range stands in the option's own entry, before the next option's.
    const size_t at = h.find("  " + name + " ");
    const size_t next = h.find("\n  --", at + 1);
    CHECK(h.substr(at, next - at).find(row.range) != std::string::npos);
  }
  // --radius, --radius-min, --radius-max, --white-balance-grid, --sobel-threshold, --threads, and the
  // words of --colors and --detector.
  CHECK(ranged == 8);
  CHECK_THAT(h, Catch::Contains("--sobel-threshold N   edge threshold 1..255"));
  CHECK_THAT(h, Catch::Contains("--threads N           pose decoding threads, 0..256"));

  TrackerOptions t = default_tracker_options();
  std::vector<std::string> in;
  std::string error;
  REQUIRE(parse_with_table({"--bayer", "BGGR", "--threads", "2", "--device", "pocl"}, list.table(), t, in, error) ==
          ParseOutcome::kRun);
  CHECK(t.bayer_given);
  CHECK(t.params.bayer == MRT_BAYER_BGGR);
  CHECK(t.params.decode_threads == 2);
  CHECK(t.device == "pocl");
  CHECK(tracker_options_error(t).empty());
  t.params.radius_min_px = 20;
  t.params.radius_max_px = 15;
  CHECK(tracker_options_error(t) == "--radius-min 20 is above --radius-max 15");
  CHECK_FALSE(default_tracker_options().bayer_given);
}

TEST_CASE("explain_missing_family: an option family this build leaves out, named with why", "[options][table]") {
  Opts o;
  std::vector<std::string> in;
  std::string error;
  REQUIRE(parse({"--publish-scale=2"}, o, in, error) == ParseOutcome::kError);
  explain_missing_family(error, "--publish", "built without protobuf-c");
  CHECK(error == "--publish-scale: built without protobuf-c");
  REQUIRE(parse({"--bogus"}, o, in, error) == ParseOutcome::kError);
  explain_missing_family(error, "--publish", "built without protobuf-c");
  CHECK(error == "unknown option '--bogus'");  // not of the family: as it was
  REQUIRE(parse({"--count", "0"}, o, in, error) == ParseOutcome::kError);
  explain_missing_family(error, "--count", "built without it");
  CHECK(error == "--count '0': expects a count in 1..8");  // a known option's error stays
}
