load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "joint_trajectory_test",
    srcs = ["joint_trajectory_test.cc"],
    deps = ["//robot/motion:joint_trajectory"],
)

pb_cc_test(
    name = "collision_checker_test",
    srcs = ["collision_checker_test.cc"],
    deps = [
        "//robot/kinematics:ur5e",
        "//robot/motion:cell_scene",
        "//robot/motion:collision_checker",
    ],
)

pb_cc_test(
    name = "transfer_planner_test",
    srcs = ["transfer_planner_test.cc"],
    deps = [
        "//robot/kinematics:ur5e",
        "//robot/motion:cell_scene",
        "//robot/motion:transfer_planner",
    ],
)
