# SwitchIt's panel localisation (Sec. 6.4.3): the panel's tag, then ICP of its reference
# capture onto the live one.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "tag_image",
    srcs = ["tag_image.cc"],
    hdrs = ["tag_image.h"],
    visibility = ["//switchit:__subpackages__"],
    deps = [
        "//geometry:image_io",
        "//third_party/apriltag",
    ],
)

pb_cc_library(
    name = "tag_detector",
    srcs = ["tag_detector.cc"],
    hdrs = ["tag_detector.h"],
    visibility = ["//switchit:__subpackages__"],
    deps = [
        ":tag_image",
        "//geometry:image_io",
        "//perception/camera:pinhole_camera",
        "//third_party/apriltag",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "panel_localizer",
    srcs = ["panel_localizer.cc"],
    hdrs = ["panel_localizer.h"],
    visibility = ["//switchit:__subpackages__"],
    deps = [
        ":tag_detector",
        "//geometry:image_io",
        "//perception/camera:depth_image",
        "//perception/camera:pinhole_camera",
        "//reconstruction:icp_registration",
        "//reconstruction:rigid_registration",
        "//reconstruction:surface_cloud",
        "//third_party/eigen",
    ],
)
