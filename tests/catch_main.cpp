// The one Catch2 main of every test program (its implementation is the
// heaviest file of the tests to compile: ~18 s here, so it is built once).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "catch_main.hpp"

// A test program that must act before Catch starts defines its own.
__attribute__((weak)) void mrt_test_before_session(int, char **) {}

int main(int argc, char **argv) {
  mrt_test_before_session(argc, argv);
  return Catch::Session().run(argc, argv);
}
