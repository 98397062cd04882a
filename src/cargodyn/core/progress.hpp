// Progress report with an ETA on stderr for long runs; silent when quiet or when the run is short.
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace cargodyn {

/// A check every Progress::update on this thread calls first, quiet or not, so that the caller of a
/// long run can stop it: the check throws (Interrupted) to stop. The Python module installs one
/// that looks for Ctrl-C; empty (the default) does nothing. Returns the check it replaced.
std::function<void()> set_interrupt_check(std::function<void()> check);

/// Prints "label  42.0 %  t = 0.84 / 2.00 s  elapsed 12 s  ETA 17 s" at most twice a second,
/// starting only after the run has taken more than `delay` seconds (short runs stay quiet).
class Progress {
public:
    Progress(std::string label, double total, bool quiet, double delay = 2.0);
    ~Progress();
    /// Report that `done` of `total` (same unit, e.g. simulated seconds) is finished.
    void update(double done);
    /// Finish the line (called by the destructor too).
    void finish();

private:
    using Clock = std::chrono::steady_clock;
    std::string label_;
    double total_;
    bool quiet_;
    double delay_;
    Clock::time_point start_;
    Clock::time_point last_print_;
    bool printed_ = false;
    bool finished_ = false;
};

}  // namespace cargodyn
