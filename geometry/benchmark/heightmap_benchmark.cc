// Heightmap benchmarks: H_t/H_b of a 10k-triangle mesh at 2 mm (rays at centres, at centres and corners, exact), and the
// whole-grid LowestZ (eq. 2.8) of a 50x50 item map over a 160x160 container map.
#include <benchmark/benchmark.h>

#include <random>

#include "geometry/heightmap.h"
#include "geometry/pose.h"
#include "geometry/primitives.h"

namespace packbot::geometry {
namespace {

// 100 segments x 51 rings: exactly 10,000 triangles, 0.1 m across (50x50 cells at 2 mm).
TriangleMesh TenThousandTriangles() { return MakeSphere(0.05, 100, 51); }

void BM_ItemHeightmaps10kTriangles2mm(benchmark::State& state) {
  const TriangleMesh mesh = TenThousandTriangles();
  HeightmapOptions options;
  options.resolution_m = 0.002;
  options.sampling = static_cast<HeightmapSampling>(state.range(0));
  const ItemHeightmapper mapper(mesh, options);  // BVH built once, as in the planner
  const Eigen::Matrix3d R = RotationFromRollPitchYaw(0.3, 0.2, 0.1);
  for (auto _ : state) {
    ItemHeightmaps maps = mapper.Compute(R);
    benchmark::DoNotOptimize(maps.top.values().data());
  }
  state.counters["triangles"] = static_cast<double>(mesh.faces.size());
}
BENCHMARK(BM_ItemHeightmaps10kTriangles2mm)->ArgName("sampling")->Arg(static_cast<int>(HeightmapSampling::kCellCentre))
    ->Arg(static_cast<int>(HeightmapSampling::kCentreAndCorners))
    ->Arg(static_cast<int>(HeightmapSampling::kExact))
    ->Unit(benchmark::kMillisecond);

// The planner's fine underside (PlannerOptions::contact_refine_resolution_m): exact maps at
// 0.5 mm, where most triangles span several cells and are clipped.
void BM_ExactItemHeightmaps10kTriangles05mm(benchmark::State& state) {
  const TriangleMesh mesh = TenThousandTriangles();
  HeightmapOptions options;
  options.resolution_m = 0.0005;
  options.sampling = HeightmapSampling::kExact;
  const ItemHeightmapper mapper(mesh, options);
  const Eigen::Matrix3d R = RotationFromRollPitchYaw(0.3, 0.2, 0.1);
  for (auto _ : state) {
    ItemHeightmaps maps = mapper.Compute(R);
    benchmark::DoNotOptimize(maps.top.values().data());
  }
  state.counters["triangles"] = static_cast<double>(mesh.faces.size());
}
BENCHMARK(BM_ExactItemHeightmaps10kTriangles05mm)->Unit(benchmark::kMillisecond);

void BM_ItemHeightmapperBuild10kTriangles(benchmark::State& state) {
  const TriangleMesh mesh = TenThousandTriangles();
  for (auto _ : state) {
    ItemHeightmapper mapper(mesh);
    benchmark::DoNotOptimize(&mapper);
  }
}
BENCHMARK(BM_ItemHeightmapperBuild10kTriangles)->Unit(benchmark::kMillisecond);

Heightmap RandomMap(int nx, int ny, float scale, double miss, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, scale);
  std::bernoulli_distribution is_miss(miss);
  Heightmap m(nx, ny, 0.002);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      m(i, j) = is_miss(rng) ? std::numeric_limits<float>::infinity() : u(rng);
  return m;
}

// state.range(0): translation step in cells (1 = every 2 mm, 5 = the planner's 1 cm).
template <Heightmap (*kLowestZ)(const Heightmap&, const Heightmap&, int)>
void BM_LowestZ160x160Container50x50Item(benchmark::State& state) {
  const Heightmap container = RandomMap(160, 160, 0.2f, 0.0, 1);
  const Heightmap item = RandomMap(50, 50, 0.05f, 0.2, 2);
  const int step = static_cast<int>(state.range(0));
  for (auto _ : state) {
    Heightmap z = kLowestZ(container, item, step);
    benchmark::DoNotOptimize(z.values().data());
  }
}
BENCHMARK_TEMPLATE(BM_LowestZ160x160Container50x50Item, LowestZGrid)
    ->Name("BM_LowestZGrid160x160Container50x50Item")
    ->ArgName("step")->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_LowestZ160x160Container50x50Item, LowestZGridBruteForce)
    ->Name("BM_LowestZGridBruteForce160x160Container50x50Item")
    ->ArgName("step")->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace packbot::geometry
