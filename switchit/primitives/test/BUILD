load("//tools/skylark:cc.bzl", "pb_cc_library", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "panel_in_front",
    testonly = True,
    visibility = ["//switchit:__subpackages__"],
    hdrs = ["panel_in_front.h"],
    deps = ["//third_party/eigen"],
)

pb_cc_test(
    name = "executor_test",
    srcs = ["executor_test.cc"],
    deps = [
        "//switchit/primitives:executor",
        "//switchit/primitives:primitives",
        "//switchit/primitives:simulated_arm",
        ":panel_in_front",
    ],
)

pb_cc_test(
    name = "driver_arm_test",
    size = "medium",
    srcs = ["driver_arm_test.cc"],
    deps = [
        "//robot/drivers/dynamixel:dynamixel_bus",
        "//robot/drivers/dynamixel:fake_dynamixel",
        "//robot/drivers/linear_actuator",
        "//robot/drivers/linear_actuator:fake_lac",
        "//robot/drivers/serial:serial_port",
        "//switchit/primitives:driver_arm",
        "//switchit/primitives:executor",
        "//switchit/primitives:primitives",
        ":panel_in_front",
    ],
)
