# The offline packing planner (dissertation Ch. 2) and its data model.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

PACKING_USERS = [
    "//nondeterministic:__subpackages__",
    "//packing:__subpackages__",
    "//perception:__subpackages__",
    "//robot:__subpackages__",
    "//tools:__subpackages__",
]

# Plans and their JSON format "packing-plan/1".
pb_cc_library(
    name = "plan",
    srcs = ["plan.cc"],
    hdrs = ["plan.h"],
    visibility = PACKING_USERS,
    deps = [
        "//geometry:atomic_file",
        "//geometry:length_unit",
        "//geometry:pose",
        "//packing/items:json_io",
        "//third_party/eigen",
        "//third_party/nlohmann_json",
    ],
)

# Items of an order as the planner sees them (mesh, mass properties, friction, class).
pb_cc_library(
    name = "pack_item",
    srcs = ["pack_item.cc"],
    hdrs = ["pack_item.h"],
    visibility = PACKING_USERS,
    deps = [
        "//geometry:length_unit",
        "//geometry:mass_properties",
        "//geometry:mesh",
        "//geometry:mesh_io",
        "//geometry:mesh_repair",
        "//packing/items:item_library",
        "//third_party/eigen",
    ],
)

# Alg. 2: orientations (stable poses x yaws, heightmaps once each) and grid candidates.
pb_cc_library(
    name = "candidates",
    srcs = ["candidates.cc"],
    hdrs = ["candidates.h"],
    visibility = PACKING_USERS,
    deps = [
        ":pack_item",
        "//geometry:heightmap",
        "//geometry:pose",
        "//geometry:stable_poses",
        "//third_party/eigen",
    ],
)

# Positioning heuristics DBLF, HM, MTA (lower score is better).
pb_cc_library(
    name = "heuristics",
    srcs = ["heuristics.cc"],
    hdrs = ["heuristics.h"],
    visibility = PACKING_USERS,
    deps = [
        ":candidates",
        "//geometry:heightmap",
    ],
)

# Heightmap-only support test that orders the candidates the stability LP sees.
pb_cc_library(
    name = "heightmap_support",
    srcs = ["heightmap_support.cc"],
    hdrs = ["heightmap_support.h"],
    visibility = ["//packing:__subpackages__"],
    deps = [
        ":candidates",
        "//geometry:heightmap",
        "//third_party/eigen",
    ],
)

# Vacuum grasps: flat-patch candidates per item, selection at a placement, top-centre mode.
pb_cc_library(
    name = "grasps",
    srcs = ["grasps.cc"],
    hdrs = ["grasps.h"],
    visibility = PACKING_USERS,
    deps = [
        "//geometry:heightmap",
        "//geometry:mesh",
        "//geometry:raycast",
        "//third_party/eigen",
    ],
)

# Clearance of the vacuum tool on its vertical path, against the pile map and the walls.
pb_cc_library(
    name = "gripper_path",
    srcs = ["gripper_path.cc"],
    hdrs = ["gripper_path.h"],
    visibility = PACKING_USERS,
    deps = [
        "//geometry:heightmap",
        "//third_party/eigen",
    ],
)

# Sec. 2.2.1: static equilibrium of a pile in a container (contact forces in friction cones,
# an LP solved with Clp).
pb_cc_library(
    name = "stability",
    srcs = ["stability.cc"],
    hdrs = ["stability.h"],
    visibility = PACKING_USERS,
    deps = [
        ":pack_item",
        "//geometry:check",
        "//geometry:collision",
        "//geometry:mesh",
        "//third_party/clp",
        "//third_party/eigen",
    ],
)

# The physics-in-the-loop interface of the planner (implemented in packing/execution).
pb_cc_library(
    name = "placement_verifier",
    hdrs = ["placement_verifier.h"],
    visibility = PACKING_USERS,
    deps = [
        ":pack_item",
        "//third_party/eigen",
    ],
)

# Alg. 3/4 pipeline with the 5D fallback, the Offline-Pack oracle (Sec. 3.3.1) and
# container optimisation.
# The closed loop's unexplained sensed pile as an immovable obstacle (Sec. 5.3.4).
pb_cc_library(
    name = "sensed_obstacle",
    srcs = ["sensed_obstacle.cc"],
    hdrs = ["sensed_obstacle.h"],
    visibility = PACKING_USERS,
    deps = [
        ":pack_item",
        "//geometry:heightmap",
        "//geometry:mesh",
    ],
)

pb_cc_library(
    name = "pile_surface",
    srcs = ["pile_surface.cc"],
    hdrs = ["pile_surface.h"],
    copts = ["-O2"],  # per candidate, also in fastbuild tests
    visibility = ["//packing/test:__pkg__"],
    deps = [
        "//geometry:cell_extremes",
        "//geometry:check",
        "//geometry:heightmap",
        "//geometry:mesh",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "pile_distance",
    srcs = ["pile_distance.cc"],
    hdrs = ["pile_distance.h"],
    visibility = ["//packing/test:__pkg__"],
    deps = [
        "//geometry:collision",
        "//geometry:mesh",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "planner",
    srcs = ["planner.cc"],
    hdrs = ["planner.h"],
    visibility = PACKING_USERS,
    deps = [
        ":candidates",
        ":grasps",
        ":gripper_path",
        ":heightmap_support",
        ":heuristics",
        ":pack_item",
        ":pile_distance",
        ":pile_surface",
        ":placement_verifier",
        ":plan",
        ":sensed_obstacle",
        ":stability",
        "//geometry:cell_extremes",
        "//geometry:convex_hull",
        "//geometry:heightmap",
        "//geometry:pose",
        "//geometry:stable_poses",
        "//packing/items:container_catalog",
        "//robot/kinematics:arm_kinematics",
        "//robot/kinematics:top_down_reach",
        "//third_party/eigen",
    ],
)

# H_c after each step of a plan (for renders and checks).
pb_cc_library(
    name = "pile_heightmaps",
    srcs = ["pile_heightmaps.cc"],
    hdrs = ["pile_heightmaps.h"],
    visibility = PACKING_USERS,
    deps = [
        ":pack_item",
        ":plan",
        "//geometry:heightmap",
    ],
)

# Independent step-by-step checks of a plan (containment, overlap, stability, tool path, IK).
pb_cc_library(
    name = "plan_checker",
    srcs = ["plan_checker.cc"],
    hdrs = ["plan_checker.h"],
    visibility = PACKING_USERS,
    deps = [
        ":pack_item",
        ":pile_heightmaps",
        ":plan",
        ":planner",
        "//geometry:collision",
        "//geometry:heightmap",
    ],
)
