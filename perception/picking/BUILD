# Perception of the picking area (Ch. 5): table plane, object segments, identification,
# pose estimation, and the study that measures them on held-out synthetic scenes.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

PICKING_USERS = [
    "//packing/cell:__subpackages__",
    "//perception:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "scene_points",
    copts = ["-O2"],  # per pixel / per point, also in fastbuild tests
    srcs = ["scene_points.cc"],
    hdrs = ["scene_points.h"],
    visibility = PICKING_USERS,
    deps = [
        "//perception/camera:depth_image",
        "//perception/camera:pinhole_camera",
        "//third_party/eigen",
        "//third_party/pcl:sample_consensus",
        "//third_party/pcl:segmentation",
    ],
)

pb_cc_library(
    name = "object_segments",
    copts = ["-O2"],  # per pixel / per point, also in fastbuild tests
    srcs = ["object_segments.cc"],
    hdrs = ["object_segments.h"],
    visibility = PICKING_USERS,
    deps = [
        ":scene_points",
        "//third_party/pcl:kdtree",
        "//third_party/pcl:search",
        "//third_party/pcl:segmentation",
    ],
)

pb_cc_library(
    name = "item_features",
    copts = ["-O2"],  # per pixel / per point, also in fastbuild tests
    srcs = ["item_features.cc"],
    hdrs = ["item_features.h"],
    visibility = PICKING_USERS,
    deps = [
        ":object_segments",
        ":scene_points",
        "//geometry:image_io",
    ],
)

pb_cc_library(
    name = "item_identifier",
    srcs = ["item_identifier.cc"],
    hdrs = ["item_identifier.h"],
    visibility = PICKING_USERS,
    deps = ["//third_party/opencv:ml"],
)

pb_cc_library(
    name = "pose_estimator",
    copts = ["-O2", "-Wno-array-bounds"],  # GCC 12 false positive inside PCL/Eigen at -O2;  # per pixel / per point, also in fastbuild tests
    srcs = ["pose_estimator.cc"],
    hdrs = ["pose_estimator.h"],
    visibility = PICKING_USERS,
    deps = [
        ":scene_points",
        "//geometry:mesh",
        "//geometry:stable_poses",
        "//third_party/pcl:kdtree",
        "//third_party/pcl:registration",
    ],
)

pb_cc_library(
    name = "picking_perception",
    srcs = ["picking_perception.cc"],
    hdrs = ["picking_perception.h"],
    visibility = PICKING_USERS,
    deps = [
        ":item_features",
        ":item_identifier",
        ":object_segments",
        ":pose_estimator",
        ":scene_points",
    ],
)

pb_cc_library(
    name = "picking_study",
    copts = ["-O2"],  # per pixel / per point, also in fastbuild tests
    srcs = ["picking_study.cc"],
    hdrs = ["picking_study.h"],
    visibility = PICKING_USERS,
    deps = [
        ":item_features",
        ":item_identifier",
        ":picking_perception",
        ":pose_estimator",
        "//perception/synthetic:picking_scene",
    ],
)
