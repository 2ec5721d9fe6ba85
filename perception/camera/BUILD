# The one camera model: pinhole intrinsics, depth images, depth noise, back-projection.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

CAMERA_USERS = [
    "//packing:__subpackages__",
    "//perception:__subpackages__",
    "//reconstruction:__subpackages__",
    "//robot:__subpackages__",
    "//switchit:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "pinhole_camera",
    srcs = ["pinhole_camera.cc"],
    hdrs = ["pinhole_camera.h"],
    visibility = CAMERA_USERS,
    deps = ["//third_party/eigen"],
)

pb_cc_library(
    name = "depth_image",
    srcs = ["depth_image.cc"],
    hdrs = ["depth_image.h"],
    visibility = CAMERA_USERS,
)

pb_cc_library(
    name = "depth_noise",
    copts = ["-O2"],  # per pixel / per point, also in fastbuild tests
    srcs = ["depth_noise.cc"],
    hdrs = ["depth_noise.h"],
    visibility = CAMERA_USERS,
    deps = [":depth_image"],
)

pb_cc_library(
    name = "point_cloud",
    srcs = ["point_cloud.cc"],
    hdrs = ["point_cloud.h"],
    visibility = CAMERA_USERS,
    deps = [
        ":depth_image",
        ":pinhole_camera",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "colour_noise",
    copts = ["-O2"],  # per pixel / per point, also in fastbuild tests
    srcs = ["colour_noise.cc"],
    hdrs = ["colour_noise.h"],
    visibility = CAMERA_USERS,
    deps = ["//geometry:image_io"],
)

pb_cc_library(
    name = "frame_directory",
    srcs = ["frame_directory.cc"],
    hdrs = ["frame_directory.h"],
    visibility = CAMERA_USERS,
    deps = [
        ":depth_image",
        ":pinhole_camera",
        "//geometry:atomic_file",
        "//geometry:image_io",
        "//third_party/nlohmann_json",
    ],
)
