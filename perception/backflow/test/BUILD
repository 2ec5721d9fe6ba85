load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "building_blocks_test",
    srcs = ["building_blocks_test.cc"],
    deps = [
        "//geometry:image_io",
        "//perception/backflow:colour_gmm",
        "//perception/backflow:grid_cut",
        "//perception/backflow:mask_components",
        "//perception/backflow:optical_flow",
        "//perception/backflow:segmentation_metrics",
        "//perception/backflow:superpixels",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "backflow_test",
    size = "medium",
    srcs = ["backflow_test.cc"],
    deps = [
        "//geometry:primitives",
        "//perception/backflow",
        "//perception/backflow:segmentation_metrics",
        "//perception/camera:pinhole_camera",
        "//perception/synthetic:inhand_sequence",
    ],
)

pb_cc_test(
    name = "study_test",
    size = "medium",
    srcs = ["study_test.cc"],
    deps = [
        "//geometry:primitives",
        "//perception/backflow:baselines",
        "//perception/backflow:segmentation_study",
        "//perception/camera:pinhole_camera",
        "//perception/synthetic:inhand_sequence",
    ],
)
