# The one renderer of synthetic camera frames, on geometry/raycast (Embree), and the scenes
# rendered with it.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

RENDER_USERS = [
    "//packing:__subpackages__",
    "//perception:__subpackages__",
    "//reconstruction:__subpackages__",
    "//switchit:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "surface_texture",
    copts = ["-O2"],  # per pixel / per point, also in fastbuild tests
    srcs = ["surface_texture.cc"],
    hdrs = [
        "seed_mix.h",
        "surface_texture.h",
    ],
    visibility = RENDER_USERS,
    deps = [
        "//geometry:image_io",
        "//third_party/eigen",
    ],
)

# Depth frames (RenderDepth) and RGB-D frames with labels (RenderRgbd), one ray casting.
pb_cc_library(
    name = "depth_renderer",
    copts = ["-O2"],  # per pixel / per point, also in fastbuild tests
    srcs = [
        "depth_renderer.cc",
        "rgbd_renderer.cc",
    ],
    hdrs = [
        "camera_rays.h",
        "depth_renderer.h",
        "rgbd_renderer.h",
    ],
    visibility = RENDER_USERS,
    deps = [
        ":surface_texture",
        "//geometry:image_io",
        "//geometry:mesh",
        "//geometry:raycast",
        "//perception/camera:depth_image",
        "//perception/camera:pinhole_camera",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "hand_model",
    srcs = ["hand_model.cc"],
    hdrs = ["hand_model.h"],
    visibility = RENDER_USERS,
    deps = [
        "//geometry:mesh",
        "//geometry:primitives",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "inhand_sequence",
    srcs = ["inhand_sequence.cc"],
    hdrs = ["inhand_sequence.h"],
    visibility = RENDER_USERS,
    deps = [
        ":depth_renderer",
        ":hand_model",
        ":surface_texture",
        "//geometry:image_io",
        "//geometry:mesh",
        "//geometry:primitives",
        "//perception/camera:colour_noise",
        "//perception/camera:depth_image",
        "//perception/camera:depth_noise",
        "//perception/camera:pinhole_camera",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "inhand_dataset",
    srcs = ["inhand_dataset.cc"],
    hdrs = ["inhand_dataset.h"],
    visibility = RENDER_USERS,
    deps = [
        ":surface_texture",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "inhand_recording",
    srcs = ["inhand_recording.cc"],
    hdrs = ["inhand_recording.h"],
    visibility = RENDER_USERS,
    deps = [
        ":inhand_sequence",
        "//geometry:atomic_file",
        "//geometry:pose",
        "//perception/camera:frame_directory",
        "//third_party/nlohmann_json",
    ],
)

# Picking-area scenes (Ch. 5): library items at stable poses on a table, noisy RGB-D.
pb_cc_library(
    name = "picking_scene",
    copts = ["-O2"],  # per pixel / per point, also in fastbuild tests
    srcs = ["picking_scene.cc"],
    hdrs = ["picking_scene.h"],
    visibility = RENDER_USERS,
    deps = [
        ":depth_renderer",
        ":surface_texture",
        "//geometry:mesh",
        "//geometry:primitives",
        "//geometry:stable_poses",
        "//perception/camera:colour_noise",
        "//perception/camera:depth_noise",
        "//perception/camera:pinhole_camera",
        "//third_party/eigen",
    ],
)
