// Runs independent jobs on a fixed number of threads. Each job writes only
// its own result slot, so results do not depend on the thread count.
#pragma once

#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace ka::exp {

inline void ParallelFor(int n, int threads, const std::function<void(int)>& job) {
  if (threads <= 1 || n <= 1) {
    for (int i = 0; i < n; ++i) job(i);
    return;
  }
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  const int t = std::min(threads, n);
  pool.reserve(static_cast<std::size_t>(t));
  for (int w = 0; w < t; ++w)
    pool.emplace_back([&] {
      for (int i = next.fetch_add(1); i < n; i = next.fetch_add(1)) job(i);
    });
  for (auto& th : pool) th.join();
}

}  // namespace ka::exp
