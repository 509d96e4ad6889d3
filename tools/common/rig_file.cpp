#include "rig_file.hpp"

#include "atomic_file.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include <opencv2/core.hpp>

namespace mrt::tools {
namespace {

bool finite_all(const double* v, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

std::string camera_problem(const CameraCalibration& cam, const std::string& where) {
  if (cam.id < 0 || cam.id > 255) return where + ".id: " + std::to_string(cam.id) + " is outside 0..255";
  if (cam.image_width <= 0 || cam.image_height <= 0 || cam.image_width > 65536 || cam.image_height > 65536) {
    return where + ".image_width/image_height: " + std::to_string(cam.image_width) + " x " +
           std::to_string(cam.image_height) + " is outside 1..65536";
  }
  const auto& k = cam.camera_matrix;
  if (!finite_all(k.data(), k.size())) return where + ".camera_matrix: not all finite";
  if (!(k[0] > 0) || !(k[4] > 0)) return where + ".camera_matrix: fx and fy must be > 0";
  if (k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1) {
    return where + ".camera_matrix: not a camera matrix (its rows must be fx s cx, 0 fy cy, 0 0 1)";
  }
  const size_t n = cam.distortion.size();
  if (n != 4 && n != 5 && n != 8) {
    return where + ".distortion_coefficients: " + std::to_string(n) +
           " terms; OpenCV's model with 4, 5 or 8 (k1 k2 p1 p2 [k3 [k4 k5 k6]]) is supported";
  }
  if (!finite_all(cam.distortion.data(), n)) return where + ".distortion_coefficients: not all finite";
  if (!finite_all(cam.rvec.data(), 3)) return where + ".rvec: not all finite";
  if (!finite_all(cam.tvec.data(), 3)) return where + ".tvec: not all finite";
  return "";
}

// A matrix node of `rows` x `cols` doubles (any of OpenCV's element types,
// or a plain sequence of numbers), as a flat row-major vector.
bool read_matrix(const cv::FileNode& node, const std::string& where, int rows, int cols,
                 std::vector<double>& out, std::string& error) {
  if (node.empty()) {
    error = where + ": missing";
    return false;
  }
  cv::Mat m;
  if (node.isSeq()) {
    for (const auto& v : node) {
      if (!v.isReal() && !v.isInt()) {
        error = where + ": not a sequence of numbers";
        return false;
      }
      out.push_back(static_cast<double>(v));
    }
  } else if (node.isMap()) {
    try {
      node >> m;
    } catch (const cv::Exception&) {
      m = cv::Mat();
    }
    if (m.empty() || m.channels() != 1) {
      error = where + ": not an opencv-matrix";
      return false;
    }
    m.convertTo(m, CV_64F);
    if (cols > 0 && rows > 0 && !(m.rows == rows && m.cols == cols)) {
      error = where + ": " + std::to_string(m.rows) + " x " + std::to_string(m.cols) + ", must be " +
              std::to_string(rows) + " x " + std::to_string(cols);
      return false;
    }
    out.assign(m.begin<double>(), m.end<double>());
  } else {
    error = where + ": not a matrix";
    return false;
  }
  if (rows > 0 && cols > 0 && out.size() != static_cast<size_t>(rows * cols)) {
    error = where + ": " + std::to_string(out.size()) + " numbers, must be " + std::to_string(rows * cols);
    return false;
  }
  return true;
}

bool read_number(const cv::FileNode& node, const std::string& where, double& out, std::string& error) {
  if (node.empty()) {
    error = where + ": missing";
    return false;
  }
  if (!node.isReal() && !node.isInt()) {
    error = where + ": not a number";
    return false;
  }
  out = static_cast<double>(node);
  return true;
}

bool read_int(const cv::FileNode& node, const std::string& where, int& out, std::string& error) {
  if (node.empty()) {
    error = where + ": missing";
    return false;
  }
  if (!node.isInt()) {
    error = where + ": not an integer";
    return false;
  }
  out = static_cast<int>(node);
  return true;
}

bool read_camera(const cv::FileNode& node, const std::string& where, CameraCalibration& cam,
                 std::string& error) {
  if (!node.isMap()) {
    error = where + ": not a mapping";
    return false;
  }
  if (!read_int(node["id"], where + ".id", cam.id, error) ||
      !read_int(node["image_width"], where + ".image_width", cam.image_width, error) ||
      !read_int(node["image_height"], where + ".image_height", cam.image_height, error)) {
    return false;
  }
  std::vector<double> v;
  if (!read_matrix(node["camera_matrix"], where + ".camera_matrix", 3, 3, v, error)) return false;
  std::copy(v.begin(), v.end(), cam.camera_matrix.begin());
  v.clear();
  // Any one-row or one-column shape: OpenCV writes 1 x N or N x 1.
  if (!read_matrix(node["distortion_coefficients"], where + ".distortion_coefficients", 0, 0, v, error)) {
    return false;
  }
  cam.distortion = v;
  for (const char* key : {"rvec", "tvec"}) {
    v.clear();
    const std::string field = where + "." + key;
    if (!read_matrix(node[key], field, 0, 0, v, error)) return false;
    if (v.size() != 3) {
      error = field + ": " + std::to_string(v.size()) + " numbers, must be 3";
      return false;
    }
    std::copy(v.begin(), v.end(), (key[0] == 'r' ? cam.rvec : cam.tvec).begin());
  }
  return true;
}

bool parse_storage(cv::FileStorage& fs, const std::string& name, RigCalibration& out, std::string& error) {
  RigCalibration rig;
  const cv::FileNode root = fs.root();
  if (!read_number(root["marker_height_mm"], name + ": marker_height_mm", rig.marker_height_mm, error) ||
      !read_number(root["marker_radius_mm"], name + ": marker_radius_mm", rig.marker_radius_mm, error)) {
    return false;
  }
  const cv::FileNode cams = root["cameras"];
  if (cams.empty() || !cams.isSeq()) {
    error = name + ": cameras: missing, or not a sequence";
    return false;
  }
  if (cams.size() > static_cast<size_t>(kMaxRigCameras)) {
    error = name + ": cameras: " + std::to_string(cams.size()) + " cameras, at most " +
            std::to_string(kMaxRigCameras);
    return false;
  }
  int index = 0;
  for (const auto& node : cams) {
    CameraCalibration cam;
    if (!read_camera(node, name + ": cameras[" + std::to_string(index) + "]", cam, error)) return false;
    rig.cameras.push_back(cam);
    ++index;
  }
  const std::string problem = rig_problem(rig);
  if (!problem.empty()) {
    error = name + ": " + problem;
    return false;
  }
  out = std::move(rig);
  return true;
}

bool open_and_parse(const std::string& source, int flags, const std::string& name, RigCalibration& out,
                    std::string& error) {
  try {
    cv::FileStorage fs(source, flags);
    if (!fs.isOpened()) {
      error = name + ": cannot be read as a YAML rig file";
      return false;
    }
    return parse_storage(fs, name, out, error);
  } catch (const cv::Exception& e) {
    // OpenCV's parser throws on malformed YAML; its message names the line.
    error = name + ": not a valid rig file: " + e.msg;
    return false;
  }
}

void write_matrix(cv::FileStorage& fs, const char* key, const double* v, int rows, int cols) {
  cv::Mat m(rows, cols, CV_64F);
  for (int i = 0; i < rows * cols; ++i) m.at<double>(i / cols, i % cols) = v[i];
  fs << key << m;
}

}  // namespace

std::string rig_problem(const RigCalibration& rig) {
  if (!std::isfinite(rig.marker_height_mm) || std::fabs(rig.marker_height_mm) > 1e5) {
    return "marker_height_mm: must be a finite height in mm";
  }
  if (!(rig.marker_radius_mm > 0) || !std::isfinite(rig.marker_radius_mm)) {
    return "marker_radius_mm: must be > 0";
  }
  if (rig.cameras.empty() || rig.cameras.size() > static_cast<size_t>(kMaxRigCameras)) {
    return "cameras: " + std::to_string(rig.cameras.size()) + " cameras, must be 1.." +
           std::to_string(kMaxRigCameras);
  }
  std::set<int> ids;
  for (size_t i = 0; i < rig.cameras.size(); ++i) {
    const std::string where = "cameras[" + std::to_string(i) + "]";
    std::string p = camera_problem(rig.cameras[i], where);
    if (!p.empty()) return p;
    if (!ids.insert(rig.cameras[i].id).second) {
      return where + ".id: " + std::to_string(rig.cameras[i].id) + " is taken by another camera";
    }
  }
  return "";
}

bool read_rig_file(const std::string& path, RigCalibration& out, std::string& error) {
  std::ifstream probe(path);
  if (!probe) {
    error = path + ": cannot open";
    return false;
  }
  probe.close();
  return open_and_parse(path, cv::FileStorage::READ, path, out, error);
}

bool parse_rig_text(const std::string& text, RigCalibration& out, std::string& error) {
  return open_and_parse(text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML,
                        "rig", out, error);
}

bool write_rig_file(const std::string& path, const RigCalibration& rig, std::string& error) {
  const std::string problem = rig_problem(rig);
  if (!problem.empty()) {
    error = path + ": " + problem;
    return false;
  }
  std::string text;
  try {
    cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    fs << "marker_height_mm" << rig.marker_height_mm;
    fs << "marker_radius_mm" << rig.marker_radius_mm;
    fs << "cameras" << "[";
    for (const auto& cam : rig.cameras) {
      fs << "{";
      fs << "id" << cam.id << "image_width" << cam.image_width << "image_height" << cam.image_height;
      write_matrix(fs, "camera_matrix", cam.camera_matrix.data(), 3, 3);
      write_matrix(fs, "distortion_coefficients", cam.distortion.data(), 1,
                   static_cast<int>(cam.distortion.size()));
      write_matrix(fs, "rvec", cam.rvec.data(), 3, 1);
      write_matrix(fs, "tvec", cam.tvec.data(), 3, 1);
      fs << "}";
    }
    fs << "]";
    text = fs.releaseAndGetString();
  } catch (const cv::Exception& e) {
    error = path + ": " + e.msg;
    return false;
  }
  return write_file_atomically(path, [&](std::ostream& os) { return static_cast<bool>(os << text); }, error);
}

}  // namespace mrt::tools
