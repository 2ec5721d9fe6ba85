# Calibration of the packing cell: the fixed cameras' extrinsics from a robot-held
# checkerboard, and the box's footprint from touched corners.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

CALIBRATION_USERS = [
    "//packing/cell:__subpackages__",
    "//robot:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "checkerboard",
    srcs = ["checkerboard.cc"],
    hdrs = ["checkerboard.h"],
    visibility = CALIBRATION_USERS,
    deps = [
        "//geometry:image_io",
        "//third_party/eigen",
        "//third_party/opencv:calib3d",
        "//third_party/opencv:imgproc",
    ],
)

pb_cc_library(
    name = "hand_eye",
    srcs = ["hand_eye.cc"],
    hdrs = ["hand_eye.h"],
    visibility = CALIBRATION_USERS,
    deps = [
        ":checkerboard",
        "//perception/camera:pinhole_camera",
        "//third_party/ceres",
        "//third_party/eigen",
        "//third_party/opencv:calib3d",
    ],
)

pb_cc_library(
    name = "box_footprint",
    srcs = ["box_footprint.cc"],
    hdrs = ["box_footprint.h"],
    visibility = CALIBRATION_USERS,
    deps = ["//third_party/eigen"],
)
