// mrt-render: writes synthetic Bayer frames and their ground truth in the
// shared/MARKER.md format (DIR/000000.pgm + DIR/000000.json, ...).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "marker_renderer.hpp"
#include "optics_spec.hpp"
#include "pgm_io.hpp"
#include "render_options.hpp"
#include "rig_set_writer.hpp"
#include "scene_truth.hpp"
#include "sequence_scene.hpp"
#include "tool_exit.hpp"
#include "truth_json.hpp"

namespace {

[[noreturn]] void die(const std::string& msg) {
  std::fprintf(stderr, "mrt-render: %s\n", msg.c_str());
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  mrt::render::RenderOptions o;
  std::string error;
  const mrt::tools::ParseOutcome outcome =
      mrt::render::parse_render_options(std::vector<std::string>(argv + 1, argv + argc), o, error);
  if (auto status = mrt::tools::exit_before_run(outcome, "mrt-render", mrt::render::render_help_text, error))
    return *status;
  const std::string &out_dir = o.out_dir, &from_truth = o.from_truth, &rig_file = o.rig_file;
  const long frames = o.frames;
  mrt::render::LayoutSpec& layout = o.layout;
  mrt::render::SceneSpec& imaging = o.imaging;
  mrt::render::OpticsSpec& optics = o.optics;
  const mrt_bayer bayer = o.bayer;
  const uint64_t seed = o.seed;
  const bool sequence = o.sequence;
  mrt::render::SequenceSpec& seq_spec = o.seq_spec;
  mrt::render::RigSetSpec& rig_set = o.rig_set;
  const bool rig_mode = o.rig_mode();
  if (rig_mode) {
    if (o.board_asked && rig_set.board_poses == 0) rig_set.board_poses = 12;
    std::string err;
    if (!rig_file.empty()) {
      mrt::tools::RigCalibration rig;
      if (!mrt::tools::read_rig_file(rig_file, rig, err)) die(err);
      rig_set.calibration = rig;
    }
    if (o.size_asked) {
      rig_set.rig.width = layout.width;
      rig_set.rig.height = layout.height;
    }
    rig_set.robots = layout.robots;
    rig_set.frames = frames;
    rig_set.seed = seed;
    rig_set.rig.seed = seed;
    rig_set.sensor.bayer = bayer;
    rig_set.sensor.noise_sigma = optics.noise_sigma;
    rig_set.sensor.blur_sigma = optics.blur_sigma;
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) die(out_dir + ": cannot create folder: " + ec.message());
    try {
      std::fprintf(stderr, "mrt-render: %s\n", mrt::render::write_rig_set(rig_set, out_dir).c_str());
    } catch (const std::exception& e) {
      die(e.what());
    }
    return 0;
  }
  if (sequence) optics.motion_blur_px = 0;  // a preset's random smear: the velocity's takes its place
  // Robots would drive over them, with the floor right at the ring where a
  // robot's body would hide it; asked for, they are there.
  if (sequence && !o.distractors_asked) layout.distractors = 0;
  mrt::render::apply_optics(optics, seed, layout, imaging);

  mrt::tools::Truth base_truth;
  std::string err;
  if (!from_truth.empty() && !mrt::tools::read_truth(from_truth, base_truth, err)) die(err);

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) die(out_dir + ": cannot create folder: " + ec.message());

  if (sequence) {
    for (int k = 0; k < 4; ++k)
      if (layout.distortion[k] != 0 || layout.radius_scale[k] != 1)
        die("--sequence takes no lens distortion or radius scales (robots cross the seams, where a lens "
            "would show them twice, and touch at one R): --optics moderate and harsh set them; add "
            "--distortion 0 --radius-scale 1 after --optics");
    seq_spec.frames = frames;
    seq_spec.seed = seed;
    try {
      const mrt::render::Sequence seq = mrt::render::make_sequence(seq_spec, layout, imaging, bayer);
      for (long f = 0; f < frames; ++f) {
        const mrt::render::RenderedFrame frame = mrt::render::render_scene(mrt::render::sequence_frame_scene(seq, f));
        char name[32];
        std::snprintf(name, sizeof name, "%06ld", f);
        const std::string stem = (std::filesystem::path(out_dir) / name).string();
        if (!mrt::tools::write_pgm(stem + ".pgm", frame.mosaic.data(), frame.width, frame.height,
                                   static_cast<size_t>(frame.width), err) ||
            !mrt::tools::write_truth(stem + ".json", mrt::render::sequence_frame_truth(seq, f), err))
          die(err);
      }
      long bounces = 0, convoys = 0;
      for (const auto& e : seq.motion.events) {
        bounces += e.kind == mrt::render::MotionEvent::WallBounce || e.kind == mrt::render::MotionEvent::RobotBounce;
        convoys += e.kind == mrt::render::MotionEvent::ConvoyFormed;
      }
      long convoy_frames = 0;
      for (const auto& c : seq.motion.convoys) convoy_frames += !c.empty();
      std::fprintf(stderr,
                   "mrt-render: %ld frames of %zu robots: %ld bounces, %ld convoys formed on the way, "
                   "touching pairs in %ld frames, %ld markers hidden, %ld misprinted\n",
                   frames, seq.robots.size(), bounces, convoys, convoy_frames, seq.faults.hidden_slots,
                   seq.faults.misprinted_slots);
    } catch (const std::exception& e) {
      die(e.what());
    }
    return 0;
  }

  try {
    for (long f = 0; f < frames; ++f) {
      // Frame seeds are spread apart so neighbouring --seed values don't
      // share frames.
      const uint64_t frame_seed = seed * 1000003ull + static_cast<uint64_t>(f);
      mrt::render::SceneSpec scene;
      layout.seed = frame_seed;
      if (!from_truth.empty()) {
        scene = mrt::render::scene_from_truth(base_truth);
      } else {
        scene = mrt::render::random_scene(layout);
        scene.bayer = bayer;
      }
      mrt::render::copy_imaging(imaging, scene);
      // random_scene adds them itself; cables and glints follow the radius
      // scales, which the truth's scene has only now.
      if (!from_truth.empty()) mrt::render::add_robot_imperfections(layout, scene);
      scene.seed = frame_seed;

      const mrt::render::RenderedFrame frame = mrt::render::render_scene(scene);
      char name[32];
      std::snprintf(name, sizeof name, "%06ld", f);
      const std::string stem = (std::filesystem::path(out_dir) / name).string();
      if (!mrt::tools::write_pgm(stem + ".pgm", frame.mosaic.data(), frame.width, frame.height,
                                 static_cast<size_t>(frame.width), err) ||
          !mrt::tools::write_truth(stem + ".json", mrt::render::truth_from_scene(scene), err))
        die(err);
    }
  } catch (const std::exception& e) {
    die(e.what());
  }
  return 0;
}
