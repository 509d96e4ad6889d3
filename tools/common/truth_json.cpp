#include "truth_json.hpp"

#include "atomic_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace mrt::tools {
namespace {

using nlohmann::json;

bool get_number(const json& obj, const char* key, const std::string& where, double& v,
                std::string& error) {
  auto it = obj.find(key);
  if (it == obj.end()) {
    error = where + ": missing \"" + key + "\"";
    return false;
  }
  if (!it->is_number()) {
    error = where + ": \"" + key + "\" is not a number";
    return false;
  }
  v = it->get<double>();
  if (!std::isfinite(v)) {
    error = where + ": \"" + key + "\" is not finite";
    return false;
  }
  return true;
}

bool get_int(const json& obj, const char* key, const std::string& where, long lo, long hi, int& v,
             std::string& error) {
  double d = 0;
  if (!get_number(obj, key, where, d, error)) return false;
  if (d != std::floor(d) || d < lo || d > hi) {
    error = where + ": \"" + key + "\" must be an integer in " + std::to_string(lo) + ".." +
            std::to_string(hi);
    return false;
  }
  v = static_cast<int>(d);
  return true;
}

}  // namespace

const char* color_name(mrt_color color) { return color == MRT_COLOR_BLUE ? "blue" : "red"; }

bool parse_truth(const std::string& text, Truth& out, std::string& error) {
  json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    error = "not valid JSON";
    return false;
  }
  if (!j.is_object()) {
    error = "top level is not a JSON object";
    return false;
  }
  Truth t;
  if (!get_int(j, "width", "truth", 1, 1 << 20, t.width, error)) return false;
  if (!get_int(j, "height", "truth", 1, 1 << 20, t.height, error)) return false;
  auto b = j.find("bayer");
  if (b == j.end() || !b->is_string()) {
    error = "truth: missing or non-string \"bayer\"";
    return false;
  }
  const std::string bname = b->get<std::string>();
  if (mrt_bayer_parse(bname.c_str(), &t.bayer) != MRT_SUCCESS) {
    // dump() quotes and escapes: the name comes from the file and may hold
    // newlines, which would break the tools' one-line error.
    error = "truth: unknown \"bayer\" " + json(bname).dump() + " (use GRBG, RGGB, BGGR or GBRG)";
    return false;
  }
  if (!get_number(j, "radius_px", "truth", t.radius_px, error)) return false;
  if (t.radius_px <= 0) {
    error = "truth: \"radius_px\" must be positive";
    return false;
  }
  if (j.contains("fps")) {
    double fps = 0;
    if (!get_number(j, "fps", "truth", fps, error)) return false;
    if (fps <= 0) {
      error = "truth: \"fps\" must be positive";
      return false;
    }
    t.fps = fps;
  }
  auto robots = j.find("robots");
  if (robots == j.end() || !robots->is_array()) {
    error = "truth: missing or non-array \"robots\"";
    return false;
  }
  for (size_t i = 0; i < robots->size(); ++i) {
    const json& r = (*robots)[i];
    const std::string where = "truth robot " + std::to_string(i);
    if (!r.is_object()) {
      error = where + ": not an object";
      return false;
    }
    TruthRobot tr;
    // 0..63 red, 64..127 blue: the id a tracker reports (MARKER.md).
    if (!get_int(r, "id", where, 0, 127, tr.id, error)) return false;
    if (!get_number(r, "x", where, tr.x, error) || !get_number(r, "y", where, tr.y, error) ||
        !get_number(r, "heading", where, tr.heading, error))
      return false;
    if (r.contains("radius")) {
      double radius = 0;
      if (!get_number(r, "radius", where, radius, error)) return false;
      if (radius <= 0) {
        error = where + ": \"radius\" must be positive";
        return false;
      }
      tr.radius = radius;
    }
    for (const char* key : {"vx", "vy"})
      if (r.contains(key)) {
        double v = 0;
        if (!get_number(r, key, where, v, error)) return false;
        (key[1] == 'x' ? tr.vx : tr.vy) = v;
      }
    if (tr.vx.has_value() != tr.vy.has_value()) {
      error = where + ": \"vx\" and \"vy\" come together";
      return false;
    }
    if (r.contains("visible")) {
      if (!r["visible"].is_boolean()) {
        error = where + ": \"visible\" is not true or false";
        return false;
      }
      tr.visible = r["visible"].get<bool>();
    }
    auto c = r.find("color");
    if (c != r.end()) {
      const std::string cn = c->is_string() ? c->get<std::string>() : std::string();
      if (cn == "red") {
        tr.color = MRT_COLOR_RED;
      } else if (cn == "blue") {
        tr.color = MRT_COLOR_BLUE;
      } else {
        error = where + ": \"color\" must be \"red\" or \"blue\"";
        return false;
      }
    }
    t.robots.push_back(tr);
  }
  out = std::move(t);
  return true;
}

bool read_truth(const std::string& path, Truth& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open for reading";
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (!parse_truth(ss.str(), out, error)) {
    error = path + ": " + error;
    return false;
  }
  return true;
}

std::string format_truth(const Truth& t) {
  // Written by hand in MARKER.md's layout (", " and ": " separators, its key
  // order) so files diff cleanly against the shared test data; numbers go
  // through nlohmann for the shortest round-trip form (13.0, 812.25).
  auto num = [](double v) { return nlohmann::json(v).dump(); };
  const char* bn = mrt_bayer_name(t.bayer);
  std::string s = "{\"width\": " + std::to_string(t.width) + ", \"height\": " +
                  std::to_string(t.height) + ", \"bayer\": \"" + (bn ? bn : "GRBG") +
                  "\", \"radius_px\": " + num(t.radius_px) +
                  (t.fps ? ", \"fps\": " + num(*t.fps) : std::string()) + ", \"robots\": [";
  for (size_t i = 0; i < t.robots.size(); ++i) {
    const TruthRobot& r = t.robots[i];
    if (i) s += ", ";
    s += "{\"id\": " + std::to_string(r.id) + ", \"x\": " + num(r.x) + ", \"y\": " + num(r.y) +
         ", \"heading\": " + num(r.heading) + ", \"color\": \"" + color_name(r.color) + "\"" +
         (r.radius ? ", \"radius\": " + num(*r.radius) : std::string()) +
         (r.vx && r.vy ? ", \"vx\": " + num(*r.vx) + ", \"vy\": " + num(*r.vy) : std::string()) +
         (r.visible ? std::string(", \"visible\": ") + (*r.visible ? "true" : "false") : std::string()) + "}";
  }
  return s + "]}";
}

bool write_truth(const std::string& path, const Truth& truth, std::string& error) {
  if (!mrt_bayer_name(truth.bayer)) {
    error = path + ": invalid Bayer pattern value";
    return false;
  }
  // JSON has no NaN/inf: nlohmann would write null, which nothing reads back.
  bool finite = std::isfinite(truth.radius_px) && truth.radius_px > 0 &&
                (!truth.fps || (std::isfinite(*truth.fps) && *truth.fps > 0));
  for (const TruthRobot& r : truth.robots)
    finite = finite && std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.heading) &&
             (!r.radius || (std::isfinite(*r.radius) && *r.radius > 0)) &&
             r.vx.has_value() == r.vy.has_value() && (!r.vx || (std::isfinite(*r.vx) && std::isfinite(*r.vy)));
  if (!finite) {
    error = path + ": non-finite or non-positive number in truth (or vx without vy)";
    return false;
  }
  return write_file_atomically(
      path,
      [&](std::ostream& out) {
        out << format_truth(truth);  // no trailing newline, like shared/testdata
        return bool(out);
      },
      error);
}

}  // namespace mrt::tools
