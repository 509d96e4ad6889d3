// The hook of tests/catch_main.cpp: called with the command line before
// Catch's session starts. A weak default does nothing; a test program that
// needs a step first (tests/live: a network namespace) defines its own.
#pragma once

void mrt_test_before_session(int argc, char **argv);
