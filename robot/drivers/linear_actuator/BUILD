# SwitchIt's linear actuator on an Actuonix/Firgelli LAC board: command format, driver with
# stall detection, and the fake board it is tested against.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

DRIVER_USERS = [
    "//robot:__subpackages__",
    "//switchit:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "lac_protocol",
    srcs = ["lac_protocol.cc"],
    hdrs = ["lac_protocol.h"],
    visibility = DRIVER_USERS,
)

pb_cc_library(
    name = "linear_actuator",
    srcs = ["linear_actuator.cc"],
    hdrs = ["linear_actuator.h"],
    visibility = DRIVER_USERS,
    deps = [
        ":lac_protocol",
        "//robot/drivers/serial:byte_stream",
    ],
)

pb_cc_library(
    name = "fake_lac",
    srcs = ["fake_lac.cc"],
    hdrs = ["fake_lac.h"],
    linkopts = ["-pthread"],
    visibility = DRIVER_USERS,
    deps = [
        ":lac_protocol",
        "//robot/drivers/serial:pseudo_terminal",
    ],
)
