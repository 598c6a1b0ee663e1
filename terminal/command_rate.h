// CommandRate: how many commands one page (or one operator over HTTP) may send, as a token
// bucket: `burst` at once, then `per_second` on average. A person answering robots sends a few
// commands a second at most (claim, answer, what the page drew); a flood is refused command by
// command, with a reply that says so, and nothing it asked is carried out. Time is passed in.
#pragma once

namespace gf::terminal {

class CommandRate {
 public:
  static constexpr double kPerSecond = 20.0;
  static constexpr double kBurst = 40.0;

  explicit CommandRate(double per_second = kPerSecond, double burst = kBurst)
      : per_second_(per_second), burst_(burst), tokens_(burst) {}

  // Whether a command sent at `now_s` (any monotonic clock, seconds) may be carried out.
  bool Allow(double now_s) {
    if (started_) {
      const double gained = (now_s - last_s_) * per_second_;
      if (gained > 0.0) tokens_ = tokens_ + gained > burst_ ? burst_ : tokens_ + gained;
    }
    started_ = true;
    last_s_ = now_s > last_s_ ? now_s : last_s_;
    if (tokens_ < 1.0 - 1e-9) return false;  // (a whole command, up to rounding)
    tokens_ -= 1.0;
    return true;
  }

 private:
  double per_second_;
  double burst_;
  double tokens_;
  double last_s_ = 0.0;
  bool started_ = false;
};

}  // namespace gf::terminal
