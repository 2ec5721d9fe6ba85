# The geometry library family: one small library per concept, shared by every planner.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

# Packages allowed to use the geometry libraries.
GEOMETRY_USERS = [
    "//geometry:__subpackages__",
    "//nondeterministic:__subpackages__",
    "//packing:__subpackages__",
    "//perception:__subpackages__",
    "//reconstruction:__subpackages__",
    "//robot:__subpackages__",
    "//switchit:__subpackages__",
    "//tests:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "check",
    hdrs = ["check.h"],
    visibility = GEOMETRY_USERS,
)

pb_cc_library(
    name = "mesh",
    srcs = ["mesh.cc"],
    hdrs = ["mesh.h"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":check",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "primitives",
    srcs = ["primitives.cc"],
    hdrs = ["primitives.h"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":check",
        ":mesh",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "length_unit",
    srcs = ["length_unit.cc"],
    hdrs = ["length_unit.h"],
    visibility = GEOMETRY_USERS,
)

pb_cc_library(
    name = "gltf_structure",
    srcs = ["gltf_structure.cc"],
    hdrs = ["gltf_structure.h"],
    visibility = ["//geometry:__subpackages__"],
    deps = ["//third_party/nlohmann_json"],
)

pb_cc_library(
    name = "mesh_io",
    srcs = ["mesh_io.cc"],
    hdrs = ["mesh_io.h"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":atomic_file",
        ":check",
        ":gltf_structure",
        ":length_unit",
        ":mesh",
        "//third_party/assimp",
    ],
)

pb_cc_library(
    name = "collision",
    srcs = ["collision.cc"],
    hdrs = ["collision.h"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":check",
        ":mesh",
        "//third_party/eigen",
        "//third_party/fcl",
    ],
)

pb_cc_library(
    name = "atomic_file",
    srcs = ["atomic_file.cc"],
    hdrs = ["atomic_file.h"],
    visibility = GEOMETRY_USERS,
)

pb_cc_library(
    name = "printable_text",
    srcs = ["printable_text.cc"],
    hdrs = ["printable_text.h"],
    visibility = GEOMETRY_USERS,
)

pb_cc_library(
    name = "pose",
    srcs = ["pose.cc"],
    hdrs = ["pose.h"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":printable_text",
        "//third_party/eigen",
        "//third_party/nlohmann_json",
    ],
)

pb_cc_library(
    name = "mass_properties",
    srcs = ["mass_properties.cc"],
    hdrs = ["mass_properties.h"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":mesh",
        "//third_party/eigen",
    ],
)

# CGAL compiles slowly: the hull lives alone in its translation unit.
pb_cc_library(
    name = "convex_hull",
    srcs = ["convex_hull.cc"],
    hdrs = ["convex_hull.h"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":mesh",
        "//third_party/cgal",
        "//third_party/eigen",
    ],
)

# Mesh repair and self-intersections: CGAL PMP, each alone in its translation unit and
# always -O2 (unoptimised CGAL makes every mesh load and test many times slower).
pb_cc_library(
    name = "mesh_repair",
    srcs = ["mesh_repair.cc"],
    hdrs = ["mesh_repair.h"],
    copts = ["-O2"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":mesh",
        "//third_party/cgal",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "point_mesh_distance",
    srcs = ["point_mesh_distance.cc"],
    hdrs = ["point_mesh_distance.h"],
    copts = ["-O2"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":mesh",
        "//third_party/cgal",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "self_intersections",
    srcs = ["self_intersections.cc"],
    hdrs = ["self_intersections.h"],
    copts = ["-O2"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":mesh",
        "//third_party/cgal",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "stable_poses",
    copts = ["-O2"],  # per pixel / per point, also in fastbuild tests
    srcs = ["stable_poses.cc"],
    hdrs = ["stable_poses.h"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":check",
        ":convex_hull",
        ":mesh",
        ":pose",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "raycast",
    srcs = ["raycast.cc"],
    hdrs = ["raycast.h"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":check",
        ":mesh",
        "//third_party/eigen",
        "//third_party/embree",
    ],
)

pb_cc_library(
    name = "cell_extremes",
    srcs = ["cell_extremes.cc"],
    hdrs = ["cell_extremes.h"],
    # Always -O2: it runs per item orientation and per candidate, also in fastbuild tests.
    copts = ["-O2"],
    visibility = GEOMETRY_USERS,
    deps = [
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "heightmap",
    srcs = ["heightmap.cc"],
    hdrs = ["heightmap.h"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":cell_extremes",
        ":check",
        ":mesh",
        ":raycast",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "image_io",
    srcs = ["image_io.cc"],
    hdrs = ["image_io.h"],
    visibility = GEOMETRY_USERS,
    deps = [
        ":atomic_file",
        ":heightmap",
        "//third_party/png",
    ],
)
