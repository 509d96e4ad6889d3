#include "test_support.hpp"

#include <algorithm>
#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace mrt_test {

namespace {

bool read_pgm(const std::string& path, Frame& f) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string magic;
  in >> magic;
  if (magic != "P5") return false;
  int vals[3];
  for (int& v : vals) {
    in >> std::ws;
    while (in.peek() == '#') {
      std::string skip;
      std::getline(in, skip);
      in >> std::ws;
    }
    in >> v;
  }
  in.get();
  if (vals[2] != 255 || vals[0] <= 0 || vals[1] <= 0) return false;
  f.width = vals[0];
  f.height = vals[1];
  f.pixels.resize(static_cast<size_t>(f.width) * f.height);
  in.read(reinterpret_cast<char*>(f.pixels.data()), static_cast<std::streamsize>(f.pixels.size()));
  return static_cast<size_t>(in.gcount()) == f.pixels.size();
}

bool read_truth(const std::string& path, Frame& f) {
  std::ifstream in(path);
  if (!in) return false;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return false;
  f.radius = j.value("radius_px", 13.0);
  if (mrt_bayer_parse(j.value("bayer", std::string("GRBG")).c_str(), &f.bayer) != MRT_SUCCESS) return false;
  for (const auto& r : j.at("robots")) {
    TruthRobot t{};
    t.id = r.at("id").get<int>();
    t.x = r.at("x").get<double>();
    t.y = r.at("y").get<double>();
    t.heading = r.at("heading").get<double>();
    t.color = r.value("color", std::string("red")) == "blue" ? 1 : 0;
    f.robots.push_back(t);
  }
  return true;
}

}  // namespace

std::string testdata_dir() {
  const char* env = std::getenv("MRT_TESTDATA");
  return env && *env ? env : "/work/shared/testdata";
}

std::vector<Frame> load_set(const std::string& set) {
  std::vector<Frame> frames;
  const std::string dir = testdata_dir() + "/" + set;
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 4 && n.compare(n.size() - 4, 4, ".pgm") == 0) names.push_back(n.substr(0, n.size() - 4));
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  for (const std::string& n : names) {
    Frame f;
    f.name = set + "/" + n;
    if (read_pgm(dir + "/" + n + ".pgm", f) && read_truth(dir + "/" + n + ".json", f))
      frames.push_back(std::move(f));
  }
  return frames;
}

}  // namespace mrt_test
