// Files and folders of the program tests: a scratch folder under the build
// tree (MRT_PROGRAMS_WORKDIR), whole-file reads and writes, and mrt-clc.
#pragma once

#include <string>
#include <vector>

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

}  // namespace mrt_test
