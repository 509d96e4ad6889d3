#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "bounded_queue.hpp"
#include "progress.hpp"

using namespace mrt::replay;

TEST_CASE("progress shows frames, fps and ETA", "[replay][progress]") {
  CHECK(format_progress(100, 400, 10.0) == "100/400 frames  10.0 fps  ETA 30 s");
  CHECK(format_progress(50, std::nullopt, 2.0) == "50 frames  25.0 fps");
  CHECK(format_progress(10, 6010, 1.0) == "10/6010 frames  10.0 fps  ETA 10 min 00 s");
  CHECK(format_progress(0, 10, 0.0) == "0/10 frames  0.0 fps");
}

TEST_CASE("the summary gives mean stage times", "[replay][progress]") {
  StageTotals t;
  mrt_timings a{};
  a.upload_ms = 1;
  a.detect_ms = 2;
  a.total_ms = 10;
  mrt_timings b = a;
  b.upload_ms = 3;
  b.total_ms = 30;
  t.add(a);
  t.add(b);
  const std::string s = format_summary(t, 0.5);
  CHECK_THAT(s, Catch::Contains("2 frames in 0.50 s: 4.0 fps"));
  CHECK_THAT(s, Catch::Contains("upload 2.000"));
  CHECK_THAT(s, Catch::Contains("detect 2.000"));
  CHECK_THAT(s, Catch::Contains("total 20.000"));
}

TEST_CASE("a non-terminal gets plain lines, quiet gets nothing", "[replay][progress]") {
  char buf[4096] = {};
  FILE* f = fmemopen(buf, sizeof buf - 1, "w");
  REQUIRE(f);
  {
    Progress p(f, false, false, 3);
    mrt_timings t{};
    for (int i = 0; i < 3; ++i) p.frame_done(t);
    p.finish();
    CHECK(p.totals().frames == 3);
  }
  std::fclose(f);
  std::string text(buf);
  CHECK(text.find('\r') == std::string::npos);
  CHECK_THAT(text, Catch::Contains("3 frames in"));

  char qbuf[256] = {};
  FILE* q = fmemopen(qbuf, sizeof qbuf - 1, "w");
  {
    Progress p(q, true, true, 3);
    mrt_timings t{};
    p.frame_done(t);
    p.finish();
  }
  std::fclose(q);
  CHECK(std::string(qbuf).empty());
}

TEST_CASE("the bounded queue keeps order and stops on cancel", "[replay][queue]") {
  BoundedQueue<int> q(2);
  // Catch2 assertions are not thread-safe: threads only record outcomes.
  std::atomic<int> refused{0};
  std::thread producer([&] {
    for (int i = 0; i < 100; ++i) refused += !q.push(i);
    q.close();
  });
  int expected = 0;
  while (auto v = q.pop()) CHECK(*v == expected++);
  producer.join();
  CHECK(expected == 100);
  CHECK(refused == 0);

  // Order by events, not by a sleep that the blocked thread may not have
  // reached yet: a shared tick orders "main cancels" against "the second
  // push returns". A push that did not block on the full queue returns
  // before main's tick (main waits for the first push, then gives the
  // thread time to reach the second); one that blocks returns after it.
  BoundedQueue<int> c(1);
  std::atomic<int> tick{0}, first_done{0}, second_returned{0}, cancel_tick{0};
  std::atomic<bool> first{false}, second{true};
  std::thread blocked([&] {
    first = c.push(1);
    first_done = ++tick;
    second = c.push(2);  // blocks on the full queue until cancel()
    second_returned = ++tick;
  });
  while (first_done.load() == 0) std::this_thread::yield();
  // Not a check: only room for a push that does not block to return.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  cancel_tick = ++tick;
  c.cancel();
  blocked.join();
  CHECK(first);
  CHECK_FALSE(second);
  CHECK(second_returned > cancel_tick);
  CHECK_FALSE(c.pop());
}
