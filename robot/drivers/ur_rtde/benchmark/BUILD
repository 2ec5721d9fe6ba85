# How fast the arm driver stops the arm after a fault. Run optimised:
#   bazel run -c opt //robot/drivers/ur_rtde/benchmark:watchdog_benchmark
load("//tools/skylark:cc.bzl", "pb_cc_benchmark")

package(default_visibility = ["//visibility:private"])

pb_cc_benchmark(
    name = "watchdog_benchmark",
    srcs = ["watchdog_benchmark.cc"],
    deps = [
        "//robot/drivers/ur_rtde:fake_ur_controller",
        "//robot/drivers/ur_rtde:ur_arm",
    ],
)
