// The live tests need 127.0.0.2..5; without them the program re-executes
// itself in a namespace of its own that has them, before Catch starts
// (tests/catch_main.cpp's hook).
#include "../catch_main.hpp"
#include "fake_arena.hpp"

void mrt_test_before_session(int argc, char **argv) { live_test::ensure_camera_addresses(argc, argv); }
