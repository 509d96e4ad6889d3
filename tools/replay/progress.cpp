#include "progress.hpp"

#include <cmath>

namespace mrt::replay {
namespace {

std::string duration_text(double s) {
  char b[32];
  if (s < 60)
    std::snprintf(b, sizeof b, "%.0f s", s);
  else if (s < 3600)
    std::snprintf(b, sizeof b, "%d min %02d s", int(s) / 60, int(s) % 60);
  else
    std::snprintf(b, sizeof b, "%d h %02d min", int(s) / 3600, int(s) % 3600 / 60);
  return b;
}

}  // namespace

std::string format_progress(size_t done, std::optional<size_t> total, double elapsed_s) {
  const double fps = elapsed_s > 0 ? done / elapsed_s : 0.0;
  char b[96];
  if (total)
    std::snprintf(b, sizeof b, "%zu/%zu frames  %.1f fps", done, *total, fps);
  else
    std::snprintf(b, sizeof b, "%zu frames  %.1f fps", done, fps);
  std::string s = b;
  if (total && fps > 0 && *total >= done) s += "  ETA " + duration_text((*total - done) / fps);
  return s;
}

void StageTotals::add(const mrt_timings& t) {
  ++frames;
  sum.upload_ms += t.upload_ms;
  sum.segment_ms += t.segment_ms;
  sum.sobel_ms += t.sobel_ms;
  sum.detect_ms += t.detect_ms;
  sum.compact_ms += t.compact_ms;
  sum.readback_ms += t.readback_ms;
  sum.cluster_ms += t.cluster_ms;
  sum.decode_ms += t.decode_ms;
  sum.total_ms += t.total_ms;
}

std::string format_summary(const StageTotals& totals, double elapsed_s) {
  const double n = totals.frames ? static_cast<double>(totals.frames) : 1.0;
  const mrt_timings& s = totals.sum;
  char b[512];
  std::snprintf(b, sizeof b,
                "%zu frames in %.2f s: %.1f fps\n"
                "mean ms per frame: upload %.3f, segment %.3f, sobel %.3f, detect %.3f, "
                "compact %.3f, readback %.3f, cluster %.3f, decode %.3f, total %.3f\n",
                totals.frames, elapsed_s, elapsed_s > 0 ? totals.frames / elapsed_s : 0.0,
                s.upload_ms / n, s.segment_ms / n, s.sobel_ms / n, s.detect_ms / n,
                s.compact_ms / n, s.readback_ms / n, s.cluster_ms / n, s.decode_ms / n,
                s.total_ms / n);
  return b;
}

Progress::Progress(FILE* out, bool live, bool quiet, std::optional<size_t> total)
    : out_(out),
      live_(live),
      quiet_(quiet),
      total_(total),
      start_(Clock::now()),
      last_print_(start_) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

void Progress::frame_done(const mrt_timings& t) {
  totals_.add(t);
  if (quiet_) return;
  const auto now = Clock::now();
  // A terminal redraws ~10 times a second; a log gets a line every 2 s.
  const auto every = live_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(2000);
  if (now - last_print_ < every) return;
  last_print_ = now;
  const std::string line = format_progress(totals_.frames, total_, elapsed_s());
  if (live_) {
    std::fprintf(out_, "\r%s\033[K", line.c_str());
    printed_live_ = true;
  } else {
    std::fprintf(out_, "mrt-replay: %s\n", line.c_str());
  }
  std::fflush(out_);
}

void Progress::finish() {
  if (quiet_) return;
  if (printed_live_) std::fprintf(out_, "\r\033[K");
  std::fprintf(out_, "%s", format_summary(totals_, elapsed_s()).c_str());
  std::fflush(out_);
}

}  // namespace mrt::replay
