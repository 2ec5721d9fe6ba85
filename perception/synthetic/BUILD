# The one renderer of synthetic camera frames, on geometry/raycast (Embree).
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "depth_renderer",
    srcs = ["depth_renderer.cc"],
    hdrs = ["depth_renderer.h"],
    visibility = [
        "//packing:__subpackages__",
        "//perception:__subpackages__",
        "//reconstruction:__subpackages__",
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        "//geometry:mesh",
        "//geometry:raycast",
        "//perception/camera:depth_image",
        "//perception/camera:pinhole_camera",
        "//third_party/eigen",
    ],
)
