load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "pan_tilt_extend_test",
    srcs = ["pan_tilt_extend_test.cc"],
    deps = ["//switchit/arm:pan_tilt_extend"],
)

pb_cc_test(
    name = "tip_calibration_test",
    srcs = ["tip_calibration_test.cc"],
    deps = [
        "//switchit/arm:pan_tilt_extend",
        "//switchit/arm:tip_calibration",
    ],
)
