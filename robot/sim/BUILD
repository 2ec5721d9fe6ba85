# Physics simulation of plan execution (dissertation Sec. 2.5.4): Bullet world with a static
# open-top container, dynamic items and a kinematic vacuum gripper; the seed's execution
# protocol and its report. Inputs are geometry types only: robot never uses packing.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

# Packages allowed to use the simulator.
SIM_USERS = [
    "//nondeterministic:__subpackages__",
    "//packing:__subpackages__",
    "//perception:__subpackages__",
    "//robot:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "convex_decomposition",
    srcs = ["convex_decomposition.cc"],
    hdrs = ["convex_decomposition.h"],
    visibility = SIM_USERS,
    deps = [
        ":convex_piece",
        ":decomposition_fidelity",
        "//geometry:atomic_file",
        "//geometry:check",
        "//geometry:mass_properties",
        "//geometry:mesh",
        "//third_party/bullet",
        "//third_party/bullet:hacd",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "convex_piece",
    srcs = ["convex_piece.cc"],
    hdrs = ["convex_piece.h"],
    visibility = SIM_USERS,
    deps = [
        "//geometry:convex_hull",
        "//geometry:mesh",
        "//third_party/bullet",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "decomposition_fidelity",
    srcs = ["decomposition_fidelity.cc"],
    hdrs = ["decomposition_fidelity.h"],
    visibility = SIM_USERS,
    deps = [
        ":convex_piece",
        "//geometry:mesh",
        "//geometry:raycast",
        "//third_party/eigen",
    ],
)

# Eigen <-> Bullet conversions, for the .cc files that drive Bullet.
pb_cc_library(
    name = "bullet_eigen",
    hdrs = ["bullet_eigen.h"],
    visibility = [
        "//robot:__subpackages__",
        "//switchit/sim:__pkg__",
    ],
    deps = [
        "//third_party/bullet",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "sim_world",
    srcs = ["sim_world.cc"],
    hdrs = ["sim_world.h"],
    visibility = SIM_USERS,
    deps = [
        ":bullet_eigen",
        ":convex_decomposition",
        ":convex_piece",
        "//geometry:check",
        "//geometry:mesh",
        "//third_party/bullet",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "execution",
    srcs = ["execution.cc"],
    hdrs = ["execution.h"],
    visibility = SIM_USERS,
    deps = [
        ":sim_world",
        "//geometry:check",
        "//geometry:mesh",
        "//geometry:pose",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "execution_report_json",
    srcs = ["execution_report_json.cc"],
    hdrs = ["execution_report_json.h"],
    visibility = SIM_USERS,
    deps = [
        ":execution",
        "//geometry:pose",
        "//third_party/nlohmann_json",
    ],
)
