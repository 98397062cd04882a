// The per-stage timer of a step (house-style B.5: the stage list is also the timer's index), one
// for every step with an `enum class Stage { ..., count }`.
#pragma once

#include <array>
#include <chrono>

namespace cargodyn {

/// Adds the time from construction to destruction to the slot of stage `s`.
template <class Stage>
class StageTimer {
  public:
    StageTimer(std::array<double, static_cast<int>(Stage::count)>& slots, Stage s)
        : slot_(slots[static_cast<int>(s)]), start_(std::chrono::steady_clock::now()) {}
    ~StageTimer() {
        slot_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    StageTimer(const StageTimer&) = delete;
    StageTimer& operator=(const StageTimer&) = delete;

  private:
    double& slot_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace cargodyn
