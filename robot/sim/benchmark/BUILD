# Speed and accuracy of the simulator's collision-shape modes. Not tests: run optimised,
#   bazel run -c opt //robot/sim/benchmark:shape_mode_comparison
load("//tools/skylark:cc.bzl", "pb_cc_binary")

package(default_visibility = ["//visibility:private"])

pb_cc_binary(
    name = "shape_mode_comparison",
    testonly = True,
    srcs = ["shape_mode_comparison.cc"],
    deps = [
        "//geometry/shapes:extrusion",
        "//robot/sim:execution",
        "//robot/sim:sim_world",
        "//robot/sim/test:test_items",
    ],
)
