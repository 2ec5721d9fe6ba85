# Dynamixel Protocol 1.0 (MX-64): wire format, the bus master, and the fake servo bus it is
# tested against.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

DRIVER_USERS = [
    "//robot:__subpackages__",
    "//switchit:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "protocol1",
    srcs = ["protocol1.cc"],
    hdrs = ["protocol1.h"],
    visibility = DRIVER_USERS,
)

pb_cc_library(
    name = "mx64",
    srcs = ["mx64.cc"],
    hdrs = ["mx64.h"],
    visibility = DRIVER_USERS,
)

pb_cc_library(
    name = "dynamixel_bus",
    srcs = ["dynamixel_bus.cc"],
    hdrs = ["dynamixel_bus.h"],
    visibility = DRIVER_USERS,
    deps = [
        ":mx64",
        ":protocol1",
        "//robot/drivers/serial:byte_stream",
    ],
)

# The fake servos (tests, and --sim runs of the real driver code).
pb_cc_library(
    name = "fake_dynamixel",
    srcs = ["fake_dynamixel.cc"],
    hdrs = ["fake_dynamixel.h"],
    linkopts = ["-pthread"],
    visibility = DRIVER_USERS,
    deps = [
        ":mx64",
        ":protocol1",
        "//robot/drivers/serial:pseudo_terminal",
    ],
)
