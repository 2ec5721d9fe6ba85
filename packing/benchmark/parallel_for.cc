#include "packing/benchmark/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace packbot::packing {

void ParallelFor(int n, int threads, const std::function<void(int)>& fn) {
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) {
    pool.emplace_back([&] {
      for (int k = next++; k < n; k = next++) fn(k);
    });
  }
  for (auto& th : pool) th.join();
}

}  // namespace packbot::packing
