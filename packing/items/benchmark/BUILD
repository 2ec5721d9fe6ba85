# Google Benchmark targets of the item catalog. Run optimised:
#   bazel run -c opt //packing/items/benchmark:catalog_benchmark
load("//tools/skylark:cc.bzl", "pb_cc_benchmark")

package(default_visibility = ["//visibility:private"])

pb_cc_benchmark(
    name = "catalog_benchmark",
    srcs = ["catalog_benchmark.cc"],
    deps = ["//packing/items:item_library"],
)
