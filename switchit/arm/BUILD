# SwitchIt's pan-tilt-extend arm (Sec. 6.4.1).
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "pan_tilt_extend",
    srcs = ["pan_tilt_extend.cc"],
    hdrs = ["pan_tilt_extend.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = ["//third_party/eigen"],
)

# Camera-to-arm calibration from tip observations (Ceres).
pb_cc_library(
    name = "tip_calibration",
    srcs = ["tip_calibration.cc"],
    hdrs = ["tip_calibration.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        ":pan_tilt_extend",
        "//third_party/ceres",
        "//third_party/eigen",
    ],
)
