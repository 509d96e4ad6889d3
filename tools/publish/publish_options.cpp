#include "publish_options.hpp"

#include "strict_number.hpp"

namespace mrt::publish {

bool is_publish_option(const std::string& name) {
  return name == "--publish" || name == "--publish-scale" || name == "--publish-origin" ||
         name == "--publish-camera-id" || name == "--publish-tracked";
}

std::string apply_publish_option(const std::string& name, const std::string& value,
                                 PublishOptions& out) {
  std::string error;
  if (name == "--publish") {
    PublishTarget t;
    if (!parse_publish_target(value, t, error)) return error;
    out.target = t;
    return "";
  }
  if (name == "--publish-tracked") {
    PublishTarget t;
    t.port = kTrackedPort;
    if (!parse_publish_target(value, t, error, kTrackedPort)) return error;
    out.tracked_target = t;
    return "";
  }
  if (name == "--publish-scale") {
    double s;
    if (!mrt::tools::parse_float(value, kPublishScaleMin, kPublishScaleMax, s) || !(s > 0))
      return "expects millimetres per pixel (> 0)";
    out.mapping.mm_per_px = s;
    return "";
  }
  if (name == "--publish-origin") {
    if (!parse_origin(value, out.mapping, error)) return error;
    out.origin_given = true;
    return "";
  }
  if (name == "--publish-camera-id") {
    long id;
    if (!mrt::tools::parse_int(value, 0, kPublishCameraIdMax, id))
      return "expects a number in " + tools::range_text(0, static_cast<double>(kPublishCameraIdMax));
    out.camera_id = static_cast<unsigned>(id);
    return "";
  }
  return "not a publish option";
}

namespace {
// publish_option_rows wants a tool's options holding the PublishOptions.
struct PublishOnly {
  PublishOptions publish;
};
}  // namespace

std::string publish_help_text() { return tools::help_of(publish_option_rows(&PublishOnly::publish)); }

}  // namespace mrt::publish
