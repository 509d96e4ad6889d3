// End-to-end golden tests on the independent sample frames of
// shared/testdata, scored exactly as shared/tools/score.py scores.
#include <dirent.h>

#include <algorithm>
#include <string>
#include <vector>

#include "api_fixture.hpp"
#include "pgm_io.hpp"

using namespace mrt_test;

namespace {

std::vector<std::string> frame_names(const std::string &dir) {
  std::vector<std::string> names;
  if (DIR *d = opendir(dir.c_str())) {
    while (dirent *e = readdir(d)) {
      std::string n = e->d_name;
      if (n.size() > 4 && n.substr(n.size() - 4) == ".pgm") names.push_back(n.substr(0, n.size() - 4));
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

struct SetResult {
  mrt::tools::Summary summary;
  WorstError worst;
};

SetResult run_set(const std::string &set, mrt_detector detector, int downscale) {
  const std::string dir = testdata(set);
  const auto names = frame_names(dir);
  REQUIRE(!names.empty());
  mrt::tools::Scorer scorer;
  WorstError worst;
  for (const auto &name : names) {
    mrt::tools::Truth truth;
    mrt::tools::GrayImage img;
    std::string err;
    REQUIRE(mrt::tools::read_truth(dir + "/" + name + ".json", truth, err));
    REQUIRE(mrt::tools::read_pgm(dir + "/" + name + ".pgm", img, err));
    mrt_params p;
    mrt_params_default(&p);
    p.width = img.width;
    p.height = img.height;
    p.bayer = truth.bayer;
    p.radius_px = float(truth.radius_px);
    p.detector = detector;
    p.downscale = downscale;
    Tracker t = make_tracker(p);
    const auto poses = scored(track(t.get(), img.pixels));
    worst.add(truth, poses, scorer.add_frame(truth, poses));
  }
  return {scorer.summary(), worst};
}

void require_golden(const SetResult &r) {
  const mrt::tools::Summary &s = r.summary;
  INFO("P " << s.pooled_precision << " R " << s.pooled_recall << " ID " << s.id_accuracy << " fp " << s.fp
            << " fn " << s.fn);
  CHECK(s.pooled_precision == 100.0);
  CHECK(s.pooled_recall == 100.0);
  CHECK(s.id_accuracy == 100.0);
  check_ideal_accuracy(s, r.worst);
}

}  // namespace

TEST_CASE("golden: shared sample frames, every detector and scale", "[golden]") {
  for (const char *set : {"small16", "rggb-r17", "arena64"}) {
    for (mrt_detector det : {MRT_DETECTOR_CSW, MRT_DETECTOR_CHT}) {
      for (int down : {1, 0}) {
        INFO(set << (det == MRT_DETECTOR_CSW ? " CSW" : " CHT") << (down ? " downscaled" : " full-res"));
        require_golden(run_set(set, det, down));
      }
    }
  }
}
