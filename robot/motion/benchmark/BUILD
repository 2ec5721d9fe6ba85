# Google Benchmark targets of the transfer motions. Run optimised:
#   bazel run -c opt //robot/motion/benchmark:transfer_benchmark
load("//tools/skylark:cc.bzl", "pb_cc_benchmark")

package(default_visibility = ["//visibility:private"])

pb_cc_benchmark(
    name = "transfer_benchmark",
    srcs = ["transfer_benchmark.cc"],
    deps = [
        "//robot/kinematics:ur5e",
        "//robot/motion:cell_scene",
        "//robot/motion:transfer_planner",
    ],
)
