load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "depth_renderer_test",
    srcs = ["depth_renderer_test.cc"],
    deps = [
        "//geometry:primitives",
        "//perception/camera:point_cloud",
        "//perception/synthetic:depth_renderer",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "rgbd_renderer_test",
    srcs = ["rgbd_renderer_test.cc"],
    deps = [
        "//geometry:primitives",
        "//perception/synthetic:depth_renderer",
        "//perception/synthetic:surface_texture",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "inhand_sequence_test",
    srcs = ["inhand_sequence_test.cc"],
    size = "medium",
    deps = [
        "//geometry:primitives",
        "//perception/camera:pinhole_camera",
        "//perception/synthetic:hand_model",
        "//perception/synthetic:inhand_sequence",
        "//third_party/eigen",
    ],
)
