// How one parallel loop's particles are split among the threads: contiguous blocks whose
// estimated work follows each thread's share of it, the shares moved by the threads' measured
// speed (the cores of a virtual machine, or of a hybrid processor, need not be equally fast, and
// the work estimate is rough). Which thread computes a particle does not change its bits, so the
// partition is free to move; contiguous blocks keep most of a particle's data in one core's
// cache from loop to loop (docs/architecture.md, "The fused step over contiguous blocks").
#pragma once

#include <chrono>
#include <cstddef>
#include <utility>
#include <vector>

namespace cargodyn::dem {

class WorkPartition {
public:
    /// The estimated work of particles [0, i) at index i, i = 0..n; filled by the loop's owner
    /// when the particles change (a neighbour-list rebuild). Empty: equal blocks.
    std::vector<double>& work_prefix() { return work_prefix_; }

    /// Particles [first, last) of thread `t` of `threads`, for `n` particles.
    std::pair<std::size_t, std::size_t> block(int t, int threads, std::size_t n) const;
    /// Equal shares for a new thread count (nothing when the count is the one it has).
    void prepare(int threads);
    /// Move each thread's share a fifth of the way towards its measured speed (share over busy
    /// time), within a factor 4 of an equal share, and clear the times.
    void rebalance();

    /// Adds the seconds of the calling thread's block of the loop to its busy time.
    class BusyTimer {
    public:
        explicit BusyTimer(WorkPartition& partition);
        ~BusyTimer();

    private:
        double& slot_;
        std::chrono::steady_clock::time_point start_;
    };

private:
    std::vector<double> work_prefix_;
    std::vector<double> share_;         ///< each thread's share of the work (sums to 1)
    std::vector<double> busy_seconds_;  ///< each thread's time in the loop since rebalance()
};

}  // namespace cargodyn::dem
