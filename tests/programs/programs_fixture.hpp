// Files and folders of the program tests: a scratch folder under the build
// tree (MRT_PROGRAMS_WORKDIR), whole-file reads and writes, and mrt-clc.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "mrt/mrt.h"
#include "scene_spec.hpp"

namespace mrt_test {

// A fresh, empty folder named `name` under the scratch folder.
std::string fresh_dir(const std::string &name);
std::string read_text(const std::string &path);
void write_text(const std::string &path, const std::string &text);
std::vector<unsigned char> read_bytes(const std::string &path);
void write_bytes(const std::string &path, const std::vector<unsigned char> &bytes);
bool exists(const std::string &path);
// Runs $MRT_CLC with `args`; its exit status.
int run_mrt_clc(const std::string &args);
// `text` with the value of the record line `key` replaced.
std::string with_record_value(const std::string &text, const std::string &key, const std::string &value);

using Context = std::unique_ptr<mrt_context, void (*)(mrt_context *)>;
using Tracker = std::unique_ptr<mrt_tracker, void (*)(mrt_tracker *)>;

// A context from `spec` (a device or a program binary); fails the test case
// with mrt_last_error() when there is none.
inline Context open_context(const std::string &spec) {
  mrt_context *c = nullptr;
  const mrt_status s = mrt_context_create(spec.c_str(), &c);
  INFO(spec << ": " << mrt_last_error());
  REQUIRE(s == MRT_SUCCESS);
  return Context(c, mrt_context_destroy);
}

// Default parameters for `frame`, red and blue rings.
inline mrt_params two_colour_params(const mrt::render::RenderedFrame &frame, mrt_bayer bayer) {
  mrt_params p;
  mrt_params_default(&p);
  p.width = frame.width;
  p.height = frame.height;
  p.bayer = bayer;
  p.num_colors = 2;
  return p;
}

}  // namespace mrt_test
