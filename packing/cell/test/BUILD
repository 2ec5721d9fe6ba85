load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "place_error_test",
    srcs = ["place_error_test.cc"],
    deps = [
        "//packing/cell:place_error",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "sensed_heightmap_test",
    srcs = ["sensed_heightmap_test.cc"],
    deps = [
        "//geometry:primitives",
        "//packing/cell:sensed_heightmap",
        "//perception/camera:depth_noise",
        "//perception/camera:point_cloud",
        "//perception/synthetic:depth_renderer",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "deviation_test",
    srcs = ["deviation_test.cc"],
    deps = [
        "//geometry:heightmap",
        "//geometry:primitives",
        "//packing/cell:deviation",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "protrusion_test",
    srcs = ["protrusion_test.cc"],
    deps = [
        "//packing/cell:protrusion",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "overhead_camera_test",
    srcs = ["overhead_camera_test.cc"],
    deps = [
        "//geometry:primitives",
        "//packing/cell:deviation",
        "//packing/cell:overhead_camera",
        "//packing/cell:protrusion",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "sim_cell_test",
    size = "medium",
    srcs = ["sim_cell_test.cc"],
    deps = [
        "//geometry:primitives",
        "//packing:pack_item",
        "//packing:planner",
        "//packing/cell:cell_strategy",
        "//packing/cell:sim_cell",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "pack_cell_journal_test",
    srcs = ["pack_cell_journal_test.cc"],
    deps = ["//packing/cell:pack_cell"],
)
