#include "cargodyn/dem/work_partition.hpp"

#include <omp.h>

#include <algorithm>

namespace cargodyn::dem {

std::pair<std::size_t, std::size_t> WorkPartition::block(int t, int threads, std::size_t n) const {
    if (work_prefix_.size() != n + 1) return {n * t / threads, n * (t + 1) / threads};
    const bool shared = share_.size() == static_cast<std::size_t>(threads);
    const double total = work_prefix_.back();
    const auto bound = [&](int k) -> std::size_t {
        if (k == 0) return 0;
        if (k == threads) return n;
        double before = 0.0;  // the work of threads [0, k)
        for (int q = 0; q < k; ++q) before += shared ? share_[q] : 1.0 / threads;
        const auto it = std::lower_bound(work_prefix_.begin(), work_prefix_.end(), total * before);
        return static_cast<std::size_t>(it - work_prefix_.begin());
    };
    return {bound(t), bound(t + 1)};
}

void WorkPartition::prepare(int threads) {
    if (share_.size() == static_cast<std::size_t>(threads)) return;
    share_.assign(threads, 1.0 / threads);
    busy_seconds_.assign(threads, 0.0);
}

void WorkPartition::rebalance() {
    // each thread's speed is its share of the work over its busy time; move the shares a part
    // of the way towards the speeds so that one noisy step does not swing them
    const std::size_t threads = share_.size();
    double total_speed = 0.0;
    bool timed = true;
    for (std::size_t t = 0; t < threads; ++t) {
        timed = timed && busy_seconds_[t] > 0.0;
        if (timed) total_speed += share_[t] / busy_seconds_[t];
    }
    if (timed)
        for (std::size_t t = 0; t < threads; ++t) {
            const double target = share_[t] / busy_seconds_[t] / total_speed;
            share_[t] = std::clamp(0.8 * share_[t] + 0.2 * target, 0.25 / threads, 4.0 / threads);
        }
    double sum = 0.0;
    for (const double x : share_) sum += x;
    for (double& x : share_) x /= sum;
    busy_seconds_.assign(threads, 0.0);
}

WorkPartition::BusyTimer::BusyTimer(WorkPartition& partition)
    : slot_(partition.busy_seconds_[omp_get_thread_num()]), start_(std::chrono::steady_clock::now()) {}

WorkPartition::BusyTimer::~BusyTimer() {
    slot_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace cargodyn::dem
