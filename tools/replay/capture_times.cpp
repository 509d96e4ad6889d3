#include "capture_times.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace mrt::replay {

std::optional<CaptureTimes> CaptureTimes::of_inputs(const std::vector<std::string> &inputs, std::string &error) {
  if (inputs.empty()) return std::nullopt;
  std::error_code ec;
  const fs::path input(inputs[0]);
  if (!fs::is_directory(input, ec)) return std::nullopt;
  const fs::path frames = fs::absolute(input, ec).lexically_normal().parent_path() / "frames.jsonl";
  if (ec || !fs::exists(frames, ec)) return std::nullopt;
  return read(frames.string(), error);
}

std::optional<CaptureTimes> CaptureTimes::read(const std::string &path, std::string &error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot read";
    return std::nullopt;
  }
  CaptureTimes t;
  t.path_ = path;
  std::string line;
  for (size_t n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string at = path + ":" + std::to_string(n) + ": ";
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
      error = at + "not a JSON object";
      return std::nullopt;
    }
    if (!j.contains("source") || !j["source"].is_string()) {
      error = at + "no \"source\"";
      return std::nullopt;
    }
    // The newest camera's host capture time, as mrt-live --track used.
    uint64_t newest = 0;
    if (j.contains("cameras") && j["cameras"].is_array())
      for (const auto &c : j["cameras"])
        if (c.is_object() && c.contains("host_ns") && c["host_ns"].is_number_unsigned())
          newest = std::max(newest, c["host_ns"].get<uint64_t>());
    if (newest == 0) {
      error = at + "no camera with a \"host_ns\" capture time";
      return std::nullopt;
    }
    t.ns_[j["source"].get<std::string>()] = newest;
  }
  return t;
}

std::optional<double> CaptureTimes::seconds(const std::string &source) const {
  auto it = ns_.find(source);
  if (it == ns_.end()) return std::nullopt;
  return double(it->second) * 1e-9;
}

}  // namespace mrt::replay
