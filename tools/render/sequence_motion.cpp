#include "sequence_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "rng.hpp"

namespace mrt::render {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();
constexpr double kWallSlack = 1e-6;  // px

// One robot's state between substeps. A convoy's follower copies its
// leader's speed and direction, and the leader drives straight.
struct Mover {
  double x = 0, y = 0;
  double speed = 0, dir = 0;         // velocity = speed * (cos dir, sin dir)
  double turn = 0, accel = 0;        // the current segment's omega and acceleration
  double segment_end = -kNever;      // when the next segment is drawn
  int leader = -1, follower = -1;    // convoy links
  double convoy_end = kNever;        // for a leader: when the convoy parts
  double convoy_free_at = -kNever;   // no new convoy before this
  double vx = 0, vy = 0;             // this substep's velocity
};

class Simulator {
 public:
  Simulator(const SequenceSpec& spec, const MotionArena& arena, const MotionStart& start)
      : s_(spec), a_(arena), h_(1.0 / (spec.fps * spec.substeps_per_frame)),
        v_min_(spec.min_speed_share * spec.max_speed_px_s), n_(static_cast<int>(start.x.size())) {
    for (int i = 0; i < n_; ++i) rngs_.push_back(Rng::stream(spec.seed * 1000003ull + i, 0xD21FEull));
    movers_.resize(n_);
    for (int i = 0; i < n_; ++i) {
      Mover& m = movers_[i];
      m.x = start.x[i];
      m.y = start.y[i];
      m.dir = start.heading[i];
      m.speed = rngs_[i].uniform(v_min_, spec.max_speed_px_s);
    }
    for (int i = 0; i < n_; ++i) {
      const int j = start.partner[i];
      if (j > i) form_convoy(i, j, -h_);
    }
    target_convoys_ = active_convoys_;
  }

  MotionTrace run() {
    MotionTrace trace;
    trace.substep_s = h_;
    const int k_sub = s_.substeps_per_frame;
    const long last_step = (s_.frames - 1) * k_sub + 1;
    std::vector<double> prev_vx(n_), prev_vy(n_);
    for (long step = 0; step <= last_step; ++step) {
      const double t = (step - 1) * h_;
      update_programs(t);
      set_velocities();
      if (step >= 1 && (step - 1) % k_sub == 0) record(trace, prev_vx, prev_vy);
      move(t, trace.events);
      // The velocity at the substep's end, after any contact in it.
      for (int i = 0; i < n_; ++i) prev_vx[i] = movers_[i].vx, prev_vy[i] = movers_[i].vy;
      advance_programs();
    }
    return trace;
  }

 private:
  void form_convoy(int leader, int follower, double t) {
    Mover &l = movers_[leader], &f = movers_[follower];
    l.follower = follower;
    f.leader = leader;
    l.turn = 0;  // straight: the follower then keeps its offset exactly
    f.speed = l.speed;
    f.dir = l.dir;
    f.vx = l.vx;
    f.vy = l.vy;
    l.convoy_end = t + rngs_[leader].uniform(s_.convoy_s_min, s_.convoy_s_max);
    ++active_convoys_;
  }

  // Both robots take a new segment turning away from the other.
  void end_convoy(int leader, double t, std::vector<MotionEvent>& events) {
    Mover& l = movers_[leader];
    const int follower = l.follower;
    Mover& f = movers_[follower];
    // Which side of the leader's direction the follower is on.
    const double side = -std::sin(l.dir) * (f.x - l.x) + std::cos(l.dir) * (f.y - l.y);
    const double sign = side >= 0 ? 1 : -1;
    for (int k : {leader, follower}) {
      Mover& m = movers_[k];
      m.turn = (k == follower ? sign : -sign) * s_.parting_turn_share * s_.max_turn_rad_s;
      m.accel = 0;
      m.segment_end = t + rngs_[k].uniform(s_.segment_s_min, s_.segment_s_max);
      m.convoy_free_at = t + s_.convoy_cooldown_s;
      m.leader = m.follower = -1;
    }
    l.convoy_end = kNever;
    --active_convoys_;
    events.push_back({MotionEvent::ConvoyEnded, t, leader, follower});
  }

  // A robot's convoy, as its leader, or -1.
  int convoy_leader(int i) const {
    if (movers_[i].follower >= 0) return i;
    return movers_[i].leader;
  }

  void update_programs(double t) {
    for (int i = 0; i < n_; ++i)
      if (movers_[i].follower >= 0 && t >= movers_[i].convoy_end) end_convoy(i, t, pending_events_);
    for (int i = 0; i < n_; ++i) {
      Mover& m = movers_[i];
      if (m.leader >= 0 || t < m.segment_end) continue;
      Rng& rng = rngs_[i];
      m.segment_end = t + rng.uniform(s_.segment_s_min, s_.segment_s_max);
      const bool straight = rng.uniform() < s_.straight_share;
      const double turn = rng.uniform(-s_.max_turn_rad_s, s_.max_turn_rad_s);
      const double accel = rng.uniform(-s_.max_accel_px_s2, s_.max_accel_px_s2);
      m.turn = straight || m.follower >= 0 ? 0 : turn;
      m.accel = straight ? 0 : accel;
    }
  }

  void set_velocities() {
    for (Mover& m : movers_) {
      m.vx = m.speed * std::cos(m.dir);
      m.vy = m.speed * std::sin(m.dir);
    }
    for (Mover& m : movers_)
      if (m.leader >= 0) m.vx = movers_[m.leader].vx, m.vy = movers_[m.leader].vy;
  }

  void record(MotionTrace& trace, const std::vector<double>& prev_vx, const std::vector<double>& prev_vy) {
    std::vector<RobotState> states(n_);
    std::vector<std::pair<int, int>> convoys;
    for (int i = 0; i < n_; ++i) {
      const Mover& m = movers_[i];
      RobotState& r = states[i];
      r.x = m.x;
      r.y = m.y;
      r.vx = 0.5 * (prev_vx[i] + m.vx);
      r.vy = 0.5 * (prev_vy[i] + m.vy);
      // A bounce reversing a robot between the two substeps leaves no mean
      // direction: then the later one's.
      r.heading = std::hypot(r.vx, r.vy) > 1e-9 * s_.max_speed_px_s ? std::atan2(r.vy, r.vx)
                                                                     : std::atan2(m.vy, m.vx);
      if (m.follower >= 0) convoys.emplace_back(i, m.follower);
    }
    trace.frames.push_back(std::move(states));
    trace.convoys.push_back(std::move(convoys));
  }

  // Earliest contact within `left` s from now, or kNever: sets kind, a, b.
  double next_contact(double left, int& a, int& b) const {
    double best = kNever;
    const double lo = a_.wall_margin, hi_x = a_.width - 1 - a_.wall_margin,
                 hi_y = a_.height - 1 - a_.wall_margin;
    auto wall_time = [](double p, double v, double lo_, double hi_) {
      if (v < 0) return p <= lo_ ? 0.0 : (lo_ - p) / v;
      if (v > 0) return p >= hi_ ? 0.0 : (hi_ - p) / v;
      return kNever;
    };
    for (int i = 0; i < n_; ++i) {
      const Mover& m = movers_[i];
      const double t = std::min(wall_time(m.x, m.vx, lo, hi_x), wall_time(m.y, m.vy, lo, hi_y));
      if (t <= left && t < best) best = t, a = i, b = -1;
    }
    const double d2 = a_.contact_distance * a_.contact_distance;
    for (int i = 0; i < n_; ++i)
      for (int j = i + 1; j < n_; ++j) {
        const Mover &p = movers_[i], &q = movers_[j];
        if (p.follower == j || p.leader == j) continue;  // a convoy keeps its offset
        const double rx = q.x - p.x, ry = q.y - p.y, ux = q.vx - p.vx, uy = q.vy - p.vy;
        const double rb = rx * ux + ry * uy;
        if (rb >= 0) continue;  // not closing
        const double c = rx * rx + ry * ry - d2, uu = ux * ux + uy * uy;
        double t;
        if (c <= 0) {
          t = 0;
        } else {
          if (std::sqrt(c + d2) - a_.contact_distance > std::sqrt(uu) * left) continue;
          const double disc = rb * rb - uu * c;
          if (disc < 0) continue;
          t = c / (-rb + std::sqrt(disc));  // the smaller root, without cancellation
        }
        if (t <= left && t < best) best = t, a = i, b = j;
      }
    return best;
  }

  void advance(double dt) {
    for (Mover& m : movers_) m.x += m.vx * dt, m.y += m.vy * dt;
  }

  void reflect(Mover& m, double nx, double ny) {
    const double along = m.vx * nx + m.vy * ny;
    if (along <= 0) return;
    m.vx -= 2 * along * nx;
    m.vy -= 2 * along * ny;
    m.dir = std::atan2(m.vy, m.vx);
  }

  void resolve_wall(int i, double t, std::vector<MotionEvent>& events) {
    const int c = convoy_leader(i);
    if (c >= 0) end_convoy(c, t, events);
    Mover& m = movers_[i];
    // The contact's time puts the centre on the wall up to rounding: within
    // kWallSlack it is there, and it is put there exactly.
    const double lo = a_.wall_margin, hi_x = a_.width - 1 - a_.wall_margin,
                 hi_y = a_.height - 1 - a_.wall_margin;
    if (m.x <= lo + kWallSlack && m.vx < 0) m.x = lo, reflect(m, -1, 0);
    if (m.x >= hi_x - kWallSlack && m.vx > 0) m.x = hi_x, reflect(m, 1, 0);
    if (m.y <= lo + kWallSlack && m.vy < 0) m.y = lo, reflect(m, 0, -1);
    if (m.y >= hi_y - kWallSlack && m.vy > 0) m.y = hi_y, reflect(m, 0, 1);
    events.push_back({MotionEvent::WallBounce, t, i, -1});
  }

  void resolve_pair(int i, int j, double t, std::vector<MotionEvent>& events) {
    for (int k : {i, j}) {
      const int c = convoy_leader(k);
      if (c >= 0) end_convoy(c, t, events);
    }
    Mover &p = movers_[i], &q = movers_[j];
    const bool may_join = active_convoys_ < target_convoys_ && t >= p.convoy_free_at && t >= q.convoy_free_at;
    if (may_join) {
      const bool i_leads = p.speed >= q.speed;
      form_convoy(i_leads ? i : j, i_leads ? j : i, t);
      events.push_back({MotionEvent::ConvoyFormed, t, i_leads ? i : j, i_leads ? j : i});
      return;
    }
    const double d = std::hypot(q.x - p.x, q.y - p.y);
    const double nx = (q.x - p.x) / d, ny = (q.y - p.y) / d;
    reflect(p, nx, ny);
    reflect(q, -nx, -ny);
    events.push_back({MotionEvent::RobotBounce, t, i, j});
  }

  void move(double t0, std::vector<MotionEvent>& events) {
    for (const MotionEvent& e : pending_events_) events.push_back(e);
    pending_events_.clear();
    double done = 0;
    const long limit = static_cast<long>(s_.max_contacts_per_substep_per_robot) * std::max(1, n_);
    for (long contacts = 0;; ++contacts) {
      if (contacts > limit)
        throw std::runtime_error("sequence: contacts did not resolve within a substep at t = " +
                                 std::to_string(t0) + " s (" + std::to_string(n_) +
                                 " robots); use fewer robots or a bigger frame");
      int a = -1, b = -1;
      const double te = next_contact(h_ - done, a, b);
      if (te == kNever) {
        advance(h_ - done);
        return;
      }
      advance(te);
      done += te;
      if (b < 0) resolve_wall(a, t0 + done, events);
      else resolve_pair(a, b, t0 + done, events);
      // A leader's velocity may have changed: its follower was released with
      // it; a new follower took its leader's at form_convoy.
    }
  }

  // Turns and accelerations between substeps; a convoy's follower follows.
  void advance_programs() {
    for (Mover& m : movers_) {
      if (m.leader >= 0) continue;
      if (m.follower >= 0) m.turn = 0;
      m.dir = std::remainder(m.dir + m.turn * h_, 2 * M_PI);
      m.speed = std::clamp(m.speed + m.accel * h_, v_min_, s_.max_speed_px_s);
    }
    for (Mover& m : movers_)
      if (m.leader >= 0) m.speed = movers_[m.leader].speed, m.dir = movers_[m.leader].dir;
  }

  const SequenceSpec& s_;
  const MotionArena& a_;
  const double h_, v_min_;
  const int n_;
  std::vector<Rng> rngs_;
  std::vector<Mover> movers_;
  std::vector<MotionEvent> pending_events_;
  int active_convoys_ = 0, target_convoys_ = 0;
};

void validate_start(const MotionArena& a, const MotionStart& s) {
  const size_t n = s.x.size();
  if (s.y.size() != n || s.heading.size() != n || s.partner.size() != n)
    bad_sequence("start: x, y, heading and partner must have one entry per robot");
  if (!(a.contact_distance > 0) || !(a.wall_margin >= 0) || !(a.width - 1 - 2 * a.wall_margin > 0) ||
      !(a.height - 1 - 2 * a.wall_margin > 0))
    bad_sequence("arena: contact distance must be positive and the walls leave room");
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.heading[i]))
      bad_sequence("start: robot " + std::to_string(i) + " has a non-finite pose");
    if (s.x[i] < a.wall_margin || s.y[i] < a.wall_margin || s.x[i] > a.width - 1 - a.wall_margin ||
        s.y[i] > a.height - 1 - a.wall_margin)
      bad_sequence("start: robot " + std::to_string(i) + " lies outside the walls");
    const int p = s.partner[i];
    if (p != -1 && (p < 0 || static_cast<size_t>(p) >= n || p == static_cast<int>(i) ||
                    s.partner[p] != static_cast<int>(i)))
      bad_sequence("start: partner of robot " + std::to_string(i) + " must be -1 or a robot naming it back");
    for (size_t j = 0; j < i; ++j)
      if (std::hypot(s.x[i] - s.x[j], s.y[i] - s.y[j]) < a.contact_distance * (1 - 1e-9))
        bad_sequence("start: robots " + std::to_string(j) + " and " + std::to_string(i) +
            " are closer than the contact distance");
  }
}

}  // namespace

MotionTrace simulate_motion(const SequenceSpec& spec, const MotionArena& arena, const MotionStart& start) {
  validate_sequence(spec);
  validate_start(arena, start);
  return Simulator(spec, arena, start).run();
}

}  // namespace mrt::render
