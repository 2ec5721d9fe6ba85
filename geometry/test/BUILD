load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "mesh_test",
    srcs = ["mesh_test.cc"],
    deps = [
        "//geometry:mesh",
        "//geometry:primitives",
    ],
)

pb_cc_test(
    name = "atomic_file_test",
    srcs = ["atomic_file_test.cc"],
    deps = ["//geometry:atomic_file"],
)

pb_cc_test(
    name = "mesh_repair_test",
    srcs = ["mesh_repair_test.cc"],
    deps = [
        "//geometry:mass_properties",
        "//geometry:mesh",
        "//geometry:mesh_repair",
        "//geometry:primitives",
    ],
)

pb_cc_test(
    name = "self_intersections_test",
    srcs = ["self_intersections_test.cc"],
    deps = [
        "//geometry:mesh",
        "//geometry:primitives",
        "//geometry:self_intersections",
    ],
)

pb_cc_test(
    name = "gltf_structure_test",
    srcs = ["gltf_structure_test.cc"],
    deps = ["//geometry:gltf_structure"],
)

pb_cc_test(
    name = "mesh_io_test",
    srcs = ["mesh_io_test.cc"],
    data = glob(["data/**"]),
    deps = [
        "//geometry:length_unit",
        "//geometry:mesh",
        "//geometry:mesh_io",
        "//geometry:primitives",
    ],
)

pb_cc_test(
    name = "collision_test",
    srcs = ["collision_test.cc"],
    deps = [
        "//geometry:collision",
        "//geometry:mesh",
        "//geometry:primitives",
    ],
)

pb_cc_test(
    name = "mass_properties_test",
    srcs = ["mass_properties_test.cc"],
    deps = [
        "//geometry:mass_properties",
        "//geometry:primitives",
    ],
)

pb_cc_test(
    name = "stable_poses_test",
    srcs = ["stable_poses_test.cc"],
    deps = [
        "//geometry:convex_hull",
        "//geometry:mass_properties",
        "//geometry:pose",
        "//geometry:primitives",
        "//geometry:stable_poses",
    ],
)

pb_cc_test(
    name = "pose_test",
    srcs = ["pose_test.cc"],
    deps = ["//geometry:pose"],
)

pb_cc_test(
    name = "raycast_test",
    srcs = ["raycast_test.cc"],
    deps = [
        "//geometry:primitives",
        "//geometry:raycast",
    ],
)

pb_cc_test(
    name = "heightmap_test",
    srcs = ["heightmap_test.cc"],
    deps = [
        "//geometry:heightmap",
        "//geometry:pose",
        "//geometry:primitives",
    ],
)

pb_cc_test(
    name = "cell_extremes_test",
    srcs = ["cell_extremes_test.cc"],
    deps = [
        "//geometry:cell_extremes",
        "//geometry:primitives",
    ],
)

pb_cc_test(
    name = "image_io_test",
    srcs = ["image_io_test.cc"],
    deps = ["//geometry:image_io"],
)

# The malformed-mesh catalog, also used by the tools' end-to-end tests.
filegroup(
    name = "bad_meshes",
    srcs = glob(["data/bad/**"]),
    visibility = ["//tools/test:__pkg__"],
)

pb_cc_test(
    name = "printable_text_test",
    srcs = ["printable_text_test.cc"],
    deps = ["//geometry:printable_text"],
)

pb_cc_test(
    name = "point_mesh_distance_test",
    srcs = ["point_mesh_distance_test.cc"],
    deps = [
        "//geometry:point_mesh_distance",
        "//geometry:primitives",
    ],
)
