// create / track / destroy 1000 times: resident memory must stay flat. The
// ASan build runs this too, where LeakSanitizer reports at exit what RSS
// sampling would miss (small leaks below the page granularity).
#include "api/api_fixture.hpp"
#include "hardening_util.hpp"

using namespace mrt_test;

namespace {
// ASan holds freed memory in quarantine (256 MiB by default), so RSS grows
// there without a leak: the sanitized build leaves the check to LeakSanitizer.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kRssIsMeaningful = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kRssIsMeaningful = false;
#else
constexpr bool kRssIsMeaningful = true;
#endif
#else
constexpr bool kRssIsMeaningful = true;
#endif
}  // namespace

TEST_CASE("1000 tracker lifetimes leave memory flat", "[hardening][leaks]") {
  const hardening::Scene s = hardening::render_scene(256, 256, 4, 3);
  mrt_params p;
  mrt_params_default(&p);
  p.width = p.height = 256;
  p.decode_threads = 2;  // threads are made per call: they must not pile up either
  auto cycle = [&] {
    mrt_tracker* t = nullptr;
    REQUIRE(mrt_tracker_create(shared_context(), &p, &t) == MRT_SUCCESS);
    std::vector<mrt_pose> poses(16);
    size_t n = 0;
    const mrt_status st =
        mrt_track_frame(t, s.frame.mosaic.data(), s.frame.mosaic.size(), poses.data(), poses.size(), &n, nullptr);
    mrt_tracker_destroy(t);
    REQUIRE(st == MRT_SUCCESS);
    REQUIRE(n == 4);
  };
  // The first cycles grow caches (kernel objects, allocator arenas); the
  // later ones must not grow anything.
  for (int i = 0; i < 100; ++i) cycle();
  const size_t warm = hardening::rss_bytes();
  for (int i = 0; i < 900; ++i) cycle();
  const size_t end = hardening::rss_bytes();
  INFO("RSS after 100 cycles " << warm / 1024 << " KiB, after 1000 " << end / 1024 << " KiB");
  // A leak of one 256 x 256 frame buffer per cycle would be 56 MiB here.
  if (kRssIsMeaningful) CHECK(end < warm + (8u << 20));
}

TEST_CASE("1000 failed creations leave memory flat", "[hardening][leaks]") {
  mrt_params p;
  mrt_params_default(&p);
  p.width = p.height = 256;
  p.max_candidates = 3;
  for (int i = 0; i < 50; ++i) {
    mrt_tracker* t = nullptr;
    REQUIRE(mrt_tracker_create(shared_context(), &p, &t) == MRT_INVALID_PARAMETER);
  }
  const size_t warm = hardening::rss_bytes();
  for (int i = 0; i < 1000; ++i) {
    mrt_tracker* t = nullptr;
    REQUIRE(mrt_tracker_create(shared_context(), &p, &t) == MRT_INVALID_PARAMETER);
  }
  if (kRssIsMeaningful) CHECK(hardening::rss_bytes() < warm + (1u << 20));
}
