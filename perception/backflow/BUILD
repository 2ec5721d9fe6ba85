# BackFlow video segmentation (dissertation Sec. 4.3.1) and its building blocks; OpenCV and
# Boost stay in the .cc files.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

BACKFLOW_USERS = [
    "//perception:__subpackages__",
    "//reconstruction:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "colour_gmm",
    srcs = ["colour_gmm.cc"],
    hdrs = ["colour_gmm.h"],
    visibility = BACKFLOW_USERS,
    deps = [
        "//third_party/eigen",
        "//third_party/opencv:core",
    ],
)

pb_cc_library(
    name = "grid_cut",
    srcs = ["grid_cut.cc"],
    hdrs = ["grid_cut.h"],
    visibility = BACKFLOW_USERS,
    deps = ["//third_party/boost:graph"],
)

pb_cc_library(
    name = "superpixels",
    srcs = ["superpixels.cc"],
    hdrs = ["superpixels.h"],
    visibility = BACKFLOW_USERS,
    deps = [
        "//geometry:image_io",
        "//third_party/opencv:imgproc",
        "//third_party/opencv:ximgproc",
    ],
)

pb_cc_library(
    name = "optical_flow",
    srcs = ["optical_flow.cc"],
    hdrs = ["optical_flow.h"],
    visibility = BACKFLOW_USERS,
    deps = [
        "//geometry:image_io",
        "//third_party/eigen",
        "//third_party/opencv:imgproc",
        "//third_party/opencv:video",
    ],
)

pb_cc_library(
    name = "mask_components",
    srcs = ["mask_components.cc"],
    hdrs = ["mask_components.h"],
    visibility = BACKFLOW_USERS,
    deps = ["//third_party/opencv:imgproc"],
)

pb_cc_library(
    name = "segmentation_metrics",
    srcs = ["segmentation_metrics.cc"],
    hdrs = ["segmentation_metrics.h"],
    visibility = BACKFLOW_USERS,
)

pb_cc_library(
    name = "backflow",
    srcs = ["backflow.cc"],
    hdrs = ["backflow.h"],
    visibility = BACKFLOW_USERS,
    deps = [
        ":colour_gmm",
        ":grid_cut",
        ":mask_components",
        ":optical_flow",
        ":superpixels",
        "//geometry:image_io",
        "//perception/camera:depth_image",
        "//third_party/eigen",
        "//third_party/opencv:imgproc",
    ],
)

pb_cc_library(
    name = "baselines",
    srcs = ["baselines.cc"],
    hdrs = ["baselines.h"],
    visibility = BACKFLOW_USERS,
    deps = [
        ":backflow",
        ":colour_gmm",
        ":mask_components",
        "//geometry:image_io",
        "//perception/camera:depth_image",
        "//third_party/eigen",
        "//third_party/opencv:imgproc",
    ],
)

pb_cc_library(
    name = "segmentation_study",
    srcs = ["segmentation_study.cc"],
    hdrs = ["segmentation_study.h"],
    visibility = BACKFLOW_USERS,
    deps = [
        ":baselines",
        ":segmentation_metrics",
        "//perception/synthetic:inhand_sequence",
    ],
)
