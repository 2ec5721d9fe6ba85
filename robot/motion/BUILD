# Transfer motions of the packing cell: the scene's obstacles, collision checks of the arm's
# link capsules and the held item (FCL), joint-space planning (OMPL RRTConnect), timing within
# the joint limits.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

MOTION_USERS = [
    "//packing/cell:__subpackages__",
    "//robot:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "cell_scene",
    srcs = ["cell_scene.cc"],
    hdrs = ["cell_scene.h"],
    visibility = MOTION_USERS,
    deps = ["//third_party/eigen"],
)

pb_cc_library(
    name = "collision_checker",
    srcs = ["collision_checker.cc"],
    hdrs = ["collision_checker.h"],
    visibility = MOTION_USERS,
    deps = [
        ":cell_scene",
        "//robot/kinematics:arm_kinematics",
        "//third_party/fcl",
    ],
)

pb_cc_library(
    name = "joint_trajectory",
    srcs = ["joint_trajectory.cc"],
    hdrs = ["joint_trajectory.h"],
    visibility = MOTION_USERS,
    deps = ["//robot/kinematics:arm_kinematics"],
)

pb_cc_library(
    name = "transfer_planner",
    srcs = ["transfer_planner.cc"],
    hdrs = ["transfer_planner.h"],
    visibility = MOTION_USERS,
    deps = [
        ":collision_checker",
        ":joint_trajectory",
        "//third_party/ompl",
    ],
)
