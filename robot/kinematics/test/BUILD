load("//tools/skylark:cc.bzl", "pb_cc_library", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

# FK/IK round-trip checks shared by the arm tests.
pb_cc_library(
    name = "ik_properties",
    testonly = True,
    hdrs = ["ik_properties.h"],
    deps = [
        "//robot/kinematics:arm_kinematics",
        "//third_party/gtest",
    ],
)

pb_cc_test(
    name = "capsule_test",
    srcs = ["capsule_test.cc"],
    deps = ["//robot/kinematics:capsule"],
)

pb_cc_test(
    name = "arm_kinematics_test",
    srcs = ["arm_kinematics_test.cc"],
    deps = ["//robot/kinematics:arm_kinematics"],
)

pb_cc_test(
    name = "ur5e_test",
    srcs = ["ur5e_test.cc"],
    deps = [
        ":ik_properties",
        "//robot/kinematics:ur5e",
    ],
)

pb_cc_test(
    name = "staubli_tx90_test",
    srcs = ["staubli_tx90_test.cc"],
    deps = [
        ":ik_properties",
        "//robot/kinematics:staubli_tx90",
    ],
)

pb_cc_test(
    name = "top_down_reach_test",
    srcs = ["top_down_reach_test.cc"],
    deps = [
        ":ik_properties",
        "//robot/kinematics:staubli_tx90",
        "//robot/kinematics:top_down_reach",
        "//robot/kinematics:ur5e",
    ],
)
