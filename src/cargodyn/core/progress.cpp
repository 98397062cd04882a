#include "cargodyn/core/progress.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace cargodyn {

namespace {
thread_local std::function<void()> interrupt_check;
}

std::function<void()> set_interrupt_check(std::function<void()> check) {
    return std::exchange(interrupt_check, std::move(check));
}

Progress::Progress(std::string label, double total, bool quiet, double delay)
    : label_(std::move(label)), total_(total), quiet_(quiet), delay_(delay),
      start_(Clock::now()), last_print_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(double done) {
    if (interrupt_check) interrupt_check();
    if (quiet_ || finished_) return;
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (elapsed < delay_) return;
    if (printed_ && std::chrono::duration<double>(now - last_print_).count() < 0.5) return;
    last_print_ = now;
    const double fraction = total_ > 0.0 ? std::clamp(done / total_, 0.0, 1.0) : 1.0;
    const double eta = fraction > 1e-9 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    fmt::print(stderr, "\r{}  {:5.1f} %  {:.3f} / {:.3f}  elapsed {:.0f} s  ETA {:.0f} s   ",
               label_, 100.0 * fraction, done, total_, elapsed, eta);
    std::fflush(stderr);
    printed_ = true;
}

void Progress::finish() {
    if (finished_) return;
    finished_ = true;
    if (printed_) {
        const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
        fmt::print(stderr, "\r{}  100.0 %  done in {:.1f} s{:30}\n", label_, elapsed, "");
    }
}

}  // namespace cargodyn
