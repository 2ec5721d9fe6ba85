# Arm kinematics for manipulation feasibility (dissertation Sec. 2.2.2 / 2.5.1): the
# ArmKinematics interface, the UR5e and Staubli TX90 models with closed-form IK, link
# capsules, and the top-down placement path check used by the packing planner.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

KINEMATICS_USERS = [
    "//nondeterministic:__subpackages__",
    "//packing:__subpackages__",
    "//robot:__subpackages__",
    "//tools:__subpackages__",
]

# A capsule (segment + radius) and its exact distance to an axis-aligned box.
pb_cc_library(
    name = "capsule",
    srcs = ["capsule.cc"],
    hdrs = ["capsule.h"],
    visibility = KINEMATICS_USERS,
    deps = ["//third_party/eigen"],
)

# The interface of a 6-axis arm: FK, closed-form IK within limits, link capsules.
pb_cc_library(
    name = "arm_kinematics",
    srcs = ["arm_kinematics.cc"],
    hdrs = ["arm_kinematics.h"],
    visibility = KINEMATICS_USERS,
    deps = [
        ":capsule",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "ur5e",
    srcs = ["ur5e.cc"],
    hdrs = ["ur5e.h"],
    visibility = KINEMATICS_USERS,
    deps = [
        ":arm_kinematics",
        ":capsule",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "staubli_tx90",
    srcs = ["staubli_tx90.cc"],
    hdrs = ["staubli_tx90.h"],
    visibility = KINEMATICS_USERS,
    deps = [
        ":arm_kinematics",
        ":capsule",
        "//third_party/eigen",
    ],
)

# Alg. 1 lines 2-4: IK, joint limits, continuity and link clearance along a vertical path.
pb_cc_library(
    name = "top_down_reach",
    srcs = ["top_down_reach.cc"],
    hdrs = ["top_down_reach.h"],
    visibility = KINEMATICS_USERS,
    deps = [
        ":arm_kinematics",
        ":capsule",
        "//third_party/eigen",
    ],
)
