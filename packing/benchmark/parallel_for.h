#pragma once
// The benches' worker pool: runs fn(k) for every k in [0, n) on a few threads.
#include <functional>

namespace packbot::packing {

/// Runs fn(k) for every k in [0, n) on max(1, threads) threads, each taking the next k as it
/// finishes one; fn must be thread-safe and must not throw (catch inside: an exception is a
/// failed job with its cause, never a lost one). Returns when all are done.
void ParallelFor(int n, int threads, const std::function<void(int)>& fn);

}  // namespace packbot::packing
