#include "known_points.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace mrt::calibrate {
namespace {

using json = nlohmann::json;

bool parse_file(const std::string& path, json& j, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  j = json::parse(text.str(), nullptr, false);
  if (j.is_discarded()) {
    error = path + ": not valid JSON";
    return false;
  }
  return true;
}

bool number(const json& o, const char* key, const std::string& where, double& v, std::string& error) {
  if (!o.is_object() || !o.contains(key) || !o[key].is_number() || !std::isfinite(o[key].get<double>())) {
    error = where + "." + key + ": missing or not a finite number";
    return false;
  }
  v = o[key].get<double>();
  return true;
}

bool point(const json& o, const char* key, const std::string& where, size_t min, size_t max,
           std::vector<double>& v, std::string& error) {
  if (!o.is_object() || !o.contains(key) || !o[key].is_array() || o[key].size() < min || o[key].size() > max) {
    error = where + "." + key + ": missing or not a list of " + std::to_string(min) +
            (max > min ? " or " + std::to_string(max) : std::string()) + " numbers";
    return false;
  }
  v.clear();
  for (const json& n : o[key]) {
    if (!n.is_number() || !std::isfinite(n.get<double>())) {
      error = where + "." + key + ": not all finite numbers";
      return false;
    }
    v.push_back(n.get<double>());
  }
  return true;
}

}  // namespace

bool read_known_robots(const std::string& path, std::vector<KnownRobot>& out, std::string& error) {
  out.clear();
  json j;
  if (!parse_file(path, j, error)) return false;
  std::string list_name = "";
  if (j.is_object() && j.contains("robots")) {
    j = j["robots"];
    list_name = "robots";
  }
  if (!j.is_array()) {
    error = path + ": not a list of robots (or an object with a \"robots\" list)";
    return false;
  }
  std::set<int> seen;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string where = path + ": " + list_name + "[" + std::to_string(i) + "]";
    const json& r = j[i];
    if (!r.is_object() || !r.contains("id") || !r["id"].is_number_integer()) {
      error = where + ".id: missing or not an integer";
      return false;
    }
    KnownRobot k;
    const long long id = r["id"].get<long long>();
    if (id < 0 || id > 127) {
      error = where + ".id: " + std::to_string(id) + " is outside 0..127 (no marker carries it)";
      return false;
    }
    k.id = static_cast<int>(id);
    if (!seen.insert(k.id).second) {
      error = where + ".id: " + std::to_string(k.id) + " is listed twice";
      return false;
    }
    const bool in_field = r.contains("field");
    const json& at = in_field ? r["field"] : r;
    const std::string at_where = in_field ? where + ".field" : where;
    if (!number(at, "x", at_where, k.x_mm, error) || !number(at, "y", at_where, k.y_mm, error)) return false;
    out.push_back(k);
  }
  return true;
}

bool read_floor_points(const std::string& path, std::vector<FloorPoint>& out, std::string& error) {
  out.clear();
  json j;
  if (!parse_file(path, j, error)) return false;
  if (!j.is_array()) {
    error = path + ": not a list of {\"pixel\": [u, v], \"field\": [x, y(, z)]} points";
    return false;
  }
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string where = path + ": [" + std::to_string(i) + "]";
    std::vector<double> px, f;
    if (!point(j[i], "pixel", where, 2, 2, px, error) || !point(j[i], "field", where, 2, 3, f, error)) return false;
    out.push_back({{px[0], px[1]}, {f[0], f[1], f.size() > 2 ? f[2] : 0.0}});
  }
  return true;
}

}  // namespace mrt::calibrate
