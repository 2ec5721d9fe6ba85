# Robotiq EPick vacuum gripper: its registers, a Modbus RTU link (libmodbus), the driver, and
# the fake gripper on a pseudo-terminal it is tested against.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

DRIVER_USERS = [
    "//packing/cell:__subpackages__",
    "//robot:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "register_link",
    srcs = ["register_link.cc"],
    hdrs = ["register_link.h"],
    visibility = DRIVER_USERS,
)

pb_cc_library(
    name = "modbus_rtu_link",
    srcs = ["modbus_rtu_link.cc"],
    hdrs = ["modbus_rtu_link.h"],
    visibility = DRIVER_USERS,
    deps = [
        ":register_link",
        "//third_party/modbus",
    ],
)

pb_cc_library(
    name = "epick_registers",
    srcs = ["epick_registers.cc"],
    hdrs = ["epick_registers.h"],
    visibility = DRIVER_USERS,
)

pb_cc_library(
    name = "epick_gripper",
    srcs = ["epick_gripper.cc"],
    hdrs = ["epick_gripper.h"],
    visibility = DRIVER_USERS,
    deps = [
        ":epick_registers",
        ":register_link",
    ],
)

# The fake gripper (tests, and --sim runs of the real driver code).
pb_cc_library(
    name = "fake_epick",
    srcs = ["fake_epick.cc"],
    hdrs = ["fake_epick.h"],
    linkopts = ["-pthread"],
    visibility = DRIVER_USERS,
    deps = [
        ":epick_registers",
        "//robot/drivers/serial:pseudo_terminal",
    ],
)
