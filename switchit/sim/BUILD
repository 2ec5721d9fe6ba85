# SwitchIt's simulated panels, as the camera sees them.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "rendered_panel",
    srcs = ["rendered_panel.cc"],
    hdrs = ["rendered_panel.h"],
    visibility = ["//switchit:__subpackages__"],
    deps = [
        "//geometry:mesh",
        "//geometry:primitives",
        "//perception/camera:colour_noise",
        "//perception/camera:depth_noise",
        "//perception/camera:pinhole_camera",
        "//perception/synthetic:depth_renderer",
        "//switchit/localization:tag_image",
        "//third_party/eigen",
    ],
)
