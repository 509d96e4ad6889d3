// The on-disk program cache of source builds: the second start-up loads the
// program the first one stored; a damaged entry is rebuilt and replaced;
// MRT_PROGRAM_CACHE=off stores nothing; different options are different
// entries.
#include <dirent.h>

#include <cstdlib>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "cl/cl_handles.hpp"
#include "cl/program_binary.hpp"
#include "cl/program_cache.hpp"
#include "cl/runtime.hpp"
#include "programs_fixture.hpp"

using namespace mrt_test;
using Origin = mrt::cl::Runtime::Origin;

namespace {

std::vector<std::string> entries(const std::string &dir) {
  std::vector<std::string> out;
  if (DIR *d = opendir(dir.c_str())) {
    while (dirent *e = readdir(d))
      if (e->d_name[0] != '.') out.push_back(e->d_name);
    closedir(d);
  }
  return out;
}

// The kernels of the program are there and usable for launches.
void check_program(const mrt::cl::Runtime &rt) {
  for (const char *name : {"segment_colors", "sobel_edges", "csw_votes", "cht_votes", "compact_candidates"}) {
    INFO(name);
    CHECK_NOTHROW(mrt::cl::make_kernel(rt.program(), name));
  }
}

// Restores MRT_PROGRAM_CACHE as the test environment set it.
struct CacheEnv {
  explicit CacheEnv(const std::string &value) { setenv("MRT_PROGRAM_CACHE", value.c_str(), 1); }
  ~CacheEnv() { setenv("MRT_PROGRAM_CACHE", "off", 1); }
};

// Sets (or, given nullptr, unsets) an environment variable; restores it.
struct EnvVar {
  EnvVar(const char *name, const char *value) : name_(name) {
    if (const char *old = std::getenv(name)) old_ = old, had_ = true;
    if (value)
      setenv(name, value, 1);
    else
      unsetenv(name);
  }
  ~EnvVar() {
    if (had_)
      setenv(name_.c_str(), old_.c_str(), 1);
    else
      unsetenv(name_.c_str());
  }
  std::string name_, old_;
  bool had_ = false;
};

}  // namespace

TEST_CASE("the program cache serves the second start-up and survives damage", "[cache]") {
  const std::string dir = fresh_dir("cache") + "/nested/mrt";
  CacheEnv env(dir);

  auto cold = mrt::cl::Runtime::create("pocl");
  CHECK(cold->program_origin() == Origin::Source);
  check_program(*cold);
  const auto files = entries(dir);
  REQUIRE(files.size() == 2);  // the binary and its record, no temporaries left

  auto warm = mrt::cl::Runtime::create("pocl");
  CHECK(warm->program_origin() == Origin::Cache);
  CHECK(warm->build_options() == cold->build_options());
  check_program(*warm);

  SECTION("a damaged entry is rebuilt and replaced") {
    const auto cache = mrt::cl::ProgramCache::from_environment();
    const std::string entry = cache.entry_path(mrt::cl::identity_of(warm->device()), warm->build_options());
    REQUIRE(exists(entry));
    auto bytes = read_bytes(entry);
    bytes.resize(bytes.size() / 2);
    write_bytes(entry, bytes);
    auto rebuilt = mrt::cl::Runtime::create("pocl");
    CHECK(rebuilt->program_origin() == Origin::Source);
    check_program(*rebuilt);
    CHECK(mrt::cl::Runtime::create("pocl")->program_origin() == Origin::Cache);
  }
  SECTION("other options are another entry") {
    auto other = mrt::cl::Runtime::create("pocl", "-DMRT_TEST_UNUSED_DEFINE=1");
    CHECK(other->program_origin() == Origin::Source);
    CHECK(entries(dir).size() == 4);
    CHECK(mrt::cl::Runtime::create("pocl", "-DMRT_TEST_UNUSED_DEFINE=1")->program_origin() == Origin::Cache);
  }
}

TEST_CASE("MRT_PROGRAM_CACHE=off builds from source every time and stores nothing", "[cache]") {
  // "off" leaves no folder to name, so the folders the library would
  // otherwise choose are handed to it: $XDG_CACHE_HOME and $HOME.
  const std::string xdg = fresh_dir("cache-off-xdg"), home = fresh_dir("cache-off-home");
  EnvVar xdg_env("XDG_CACHE_HOME", xdg.c_str()), home_env("HOME", home.c_str());
  {
    CacheEnv env("off");
    CHECK_FALSE(mrt::cl::ProgramCache::from_environment().enabled());
    CHECK(mrt::cl::Runtime::create("pocl")->program_origin() == Origin::Source);
    CHECK(mrt::cl::Runtime::create("pocl")->program_origin() == Origin::Source);
    CHECK(entries(xdg).empty());
    CHECK(entries(home).empty());
  }
  // The same folders with the cache on: the library does write there, so
  // the empty folders above are the "off" at work, not a cache that went
  // elsewhere.
  {
    EnvVar unset("MRT_PROGRAM_CACHE", nullptr);
    REQUIRE(mrt::cl::ProgramCache::from_environment().dir() == xdg + "/mrt");
    CHECK(mrt::cl::Runtime::create("pocl")->program_origin() == Origin::Source);
    CHECK(entries(xdg + "/mrt").size() == 2);
    CHECK(mrt::cl::Runtime::create("pocl")->program_origin() == Origin::Cache);
    CHECK(entries(home).empty());
  }
}
