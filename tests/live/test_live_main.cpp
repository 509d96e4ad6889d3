// The live tests need 127.0.0.2..5; without them the program re-executes
// itself in a namespace of its own that has them, before Catch starts.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "fake_arena.hpp"

int main(int argc, char** argv) {
  live_test::ensure_camera_addresses(argc, argv);
  return Catch::Session().run(argc, argv);
}
