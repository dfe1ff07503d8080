#pragma once
/// A wall-clock limit on one detection (never hang). Stages check it between steps and
/// stop early when it has passed; what they found so far stays valid, and the report says where
/// detection stopped (`document.stopped_at`). A run that finishes within its limit is unaffected:
/// the output depends on the input and options only. A run cut short depends on the machine's
/// speed as well, which is why the limit is generous by default.
#include <chrono>

namespace vecsym {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  /// No limit.
  Deadline() = default;
  /// `seconds` from now; zero or less means no limit.
  static Deadline after(double seconds) {
    Deadline d;
    if (seconds > 0) {
      d.limited_ = true;
      d.end_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    }
    return d;
  }
  bool limited() const { return limited_; }
  /// True once the limit has passed (always false without a limit).
  bool expired() const { return limited_ && Clock::now() >= end_; }

 private:
  bool limited_ = false;
  Clock::time_point end_{};
};

}  // namespace vecsym
