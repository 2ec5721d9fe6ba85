load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "building_blocks_test",
    srcs = ["building_blocks_test.cc"],
    deps = [
        "//geometry:mesh",
        "//geometry:primitives",
        "//perception/camera:pinhole_camera",
        "//reconstruction:feature_registration",
        "//reconstruction:icp_registration",
        "//reconstruction:poisson_surface",
        "//reconstruction:pose_graph",
        "//reconstruction:reconstruction_error",
        "//reconstruction:surface_cloud",
        "//reconstruction:voxel_fusion",
    ],
)

pb_cc_test(
    name = "scan_test",
    size = "medium",
    srcs = ["scan_test.cc"],
    deps = [
        "//geometry:mesh",
        "//geometry:primitives",
        "//perception/camera:frame_directory",
        "//perception/camera:pinhole_camera",
        "//perception/synthetic:inhand_sequence",
        "//reconstruction:model_study",
        "//reconstruction:reconstruction_error",
        "//reconstruction:recording_scan",
        "//reconstruction:scan_pipeline",
    ],
)
