# SwitchIt's motion primitives (Sec. 6.4.6), their executor, and the simulated arm.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

SWITCHIT_USERS = [
    "//switchit:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "primitives",
    srcs = ["primitives.cc"],
    hdrs = ["primitives.h"],
    visibility = SWITCHIT_USERS,
    deps = ["//third_party/eigen"],
)

pb_cc_library(
    name = "arm_device",
    hdrs = ["arm_device.h"],
    visibility = SWITCHIT_USERS,
    deps = ["//switchit/arm:pan_tilt_extend"],
)

pb_cc_library(
    name = "executor",
    srcs = ["executor.cc"],
    hdrs = ["executor.h"],
    visibility = SWITCHIT_USERS,
    deps = [
        ":arm_device",
        ":primitives",
        "//robot/drivers/linear_actuator",
        "//switchit/arm:tip_calibration",
    ],
)

pb_cc_library(
    name = "simulated_arm",
    srcs = ["simulated_arm.cc"],
    hdrs = ["simulated_arm.h"],
    visibility = SWITCHIT_USERS,
    deps = [
        ":arm_device",
        "//switchit/arm:tip_calibration",
    ],
)

# The arm on its hardware: two MX-64 on a Dynamixel bus and the LAC actuator.
pb_cc_library(
    name = "driver_arm",
    srcs = ["driver_arm.cc"],
    hdrs = ["driver_arm.h"],
    visibility = SWITCHIT_USERS,
    deps = [
        ":arm_device",
        "//robot/drivers/dynamixel:dynamixel_bus",
        "//robot/drivers/dynamixel:mx64",
        "//robot/drivers/linear_actuator",
    ],
)
