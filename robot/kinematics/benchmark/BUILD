# Google Benchmark targets of the kinematics. Run optimised:
#   bazel run -c opt //robot/kinematics/benchmark:top_down_reach_benchmark
load("//tools/skylark:cc.bzl", "pb_cc_benchmark")

package(default_visibility = ["//visibility:private"])

pb_cc_benchmark(
    name = "top_down_reach_benchmark",
    srcs = ["top_down_reach_benchmark.cc"],
    deps = [
        "//robot/kinematics:staubli_tx90",
        "//robot/kinematics:top_down_reach",
        "//robot/kinematics:ur5e",
    ],
)
