# SwitchIt's operator (Sec. 6.4): a panel's zones in its frame, reading a state and the
# primitive that changes it, and a sequence of steps run on an arm through a camera.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "button_zones",
    srcs = ["button_zones.cc"],
    hdrs = ["button_zones.h"],
    visibility = ["//switchit:__subpackages__"],
    deps = [
        "//geometry:image_io",
        "//perception/camera:depth_image",
        "//perception/camera:pinhole_camera",
        "//switchit/model:button_type",
        "//switchit/panel",
        "//switchit/state:two_halves",
        "//switchit/state:zone_sampling",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "button_operation",
    srcs = ["button_operation.cc"],
    hdrs = ["button_operation.h"],
    visibility = ["//switchit:__subpackages__"],
    deps = [
        ":button_zones",
        "//geometry:image_io",
        "//perception/camera:depth_image",
        "//perception/camera:pinhole_camera",
        "//switchit/primitives",
        "//switchit/state:two_halves",
        "//switchit/state:zone_sampling",
    ],
)

pb_cc_library(
    name = "rgbd_camera",
    hdrs = ["rgbd_camera.h"],
    visibility = ["//switchit:__subpackages__"],
    deps = [
        "//geometry:image_io",
        "//perception/camera:depth_image",
        "//perception/camera:pinhole_camera",
    ],
)

pb_cc_library(
    name = "panel_session",
    srcs = ["panel_session.cc"],
    hdrs = ["panel_session.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        ":button_operation",
        ":button_zones",
        ":rgbd_camera",
        "//switchit/arm:tip_calibration",
        "//switchit/localization:panel_localizer",
        "//switchit/panel",
        "//switchit/primitives",
        "//switchit/primitives:arm_device",
        "//switchit/primitives:executor",
        "//third_party/eigen",
    ],
)
