load("//tools/skylark:cc.bzl", "pb_cc_library", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "test_library",
    testonly = True,
    hdrs = ["test_library.h"],
    deps = [
        "//geometry:mass_properties",
        "//geometry:primitives",
        "//perception/synthetic:picking_scene",
    ],
)

pb_cc_test(
    name = "picking_scene_test",
    srcs = ["picking_scene_test.cc"],
    deps = [
        ":test_library",
        "//perception/synthetic:picking_scene",
    ],
)

pb_cc_test(
    name = "segmentation_test",
    srcs = ["segmentation_test.cc"],
    deps = [
        ":test_library",
        "//perception/picking:picking_perception",
        "//perception/synthetic:picking_scene",
    ],
)

pb_cc_test(
    name = "pose_estimator_test",
    srcs = ["pose_estimator_test.cc"],
    deps = [
        ":test_library",
        "//perception/picking:pose_estimator",
        "//perception/picking:scene_points",
        "//perception/synthetic:picking_scene",
    ],
)

pb_cc_test(
    name = "picking_study_test",
    size = "medium",
    srcs = ["picking_study_test.cc"],
    deps = [
        ":test_library",
        "//perception/picking:picking_study",
    ],
)
