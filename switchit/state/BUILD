# SwitchIt's state detection (Sec. 6.4.5): the two-halves test and LED state.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "two_halves",
    srcs = ["two_halves.cc"],
    hdrs = ["two_halves.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = ["//third_party/eigen"],
)

pb_cc_library(
    name = "zone_sampling",
    srcs = ["zone_sampling.cc"],
    hdrs = ["zone_sampling.h"],
    visibility = ["//switchit:__subpackages__"],
    deps = [
        "//geometry:image_io",
        "//perception/camera:depth_image",
        "//perception/camera:pinhole_camera",
        "//third_party/eigen",
    ],
)
