// The machine's memory rates on one core, for reading the fluid's cost in doc/speed.md
// against them (a benchmark, not a test): a triad over arrays far larger than the caches
// (c = a + 3 b: 24 bytes moved per element, write-allocate not counted) and a gather in
// random order (8 bytes used per 64-byte line fetched). Best of five passes each.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

namespace {

double seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

int main()
{
  const std::size_t n = std::size_t(1) << 25; // 256 MB per array
  std::vector<double> a(n, 1.0), b(n, 2.0), c(n, 0.0);
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(1));
  double triad = 1e30, gather = 1e30, sum = 0.0;
  for (int pass = 0; pass < 5; ++pass) {
    auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i) c[i] = a[i] + 3.0 * b[i];
    triad = std::min(triad, seconds(t0));
    t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i) sum += a[order[i]];
    gather = std::min(gather, seconds(t0));
  }
  std::printf("triad %.1f GB/s; random gather %.1f ns per element (checksum %g)\n",
              24.0 * n / triad / 1e9, 1e9 * gather / n, sum + c[n / 2]);
  return 0;
}
