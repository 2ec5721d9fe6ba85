# Plans in the physics simulator (dissertation Sec. 2.5.4 and Ch. 5): the plan-to-simulator
# bridge (meshes, mass properties, grasp frames, pose errors, failure causes, pile renders)
# and the planner's physics-in-the-loop check. robot/sim never sees packing; this package
# joins them.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

EXECUTION_USERS = [
    "//nondeterministic:__subpackages__",
    "//packing:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "plan_execution",
    srcs = ["plan_execution.cc"],
    hdrs = ["plan_execution.h"],
    visibility = EXECUTION_USERS,
    deps = [
        "//geometry:heightmap",
        "//geometry:mass_properties",
        "//geometry:mesh",
        "//geometry:mesh_io",
        "//geometry:raycast",
        "//packing:pack_item",
        "//packing:plan",
        "//robot/sim:execution",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "physics_verifier",
    srcs = ["physics_verifier.cc"],
    hdrs = ["physics_verifier.h"],
    visibility = EXECUTION_USERS,
    deps = [
        ":plan_execution",
        "//geometry:pose",
        "//packing:pack_item",
        "//packing:placement_verifier",
        "//robot/sim:execution",
        "//third_party/eigen",
    ],
)
