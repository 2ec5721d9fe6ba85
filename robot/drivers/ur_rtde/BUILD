# Universal Robots: the RTDE protocol (30004) and client, URScript lines for the secondary
# interface (30002), the arm driver with its stop-on-fault watch, and the fake controller
# they are tested against.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

DRIVER_USERS = [
    "//packing/cell:__subpackages__",
    "//robot:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "rtde_protocol",
    srcs = ["rtde_protocol.cc"],
    hdrs = ["rtde_protocol.h"],
    visibility = DRIVER_USERS,
)

pb_cc_library(
    name = "rtde_client",
    srcs = ["rtde_client.cc"],
    hdrs = ["rtde_client.h"],
    visibility = DRIVER_USERS,
    deps = [
        ":rtde_protocol",
        "//robot/drivers/serial:byte_stream",
    ],
)

pb_cc_library(
    name = "urscript",
    srcs = ["urscript.cc"],
    hdrs = ["urscript.h"],
    visibility = DRIVER_USERS,
)

pb_cc_library(
    name = "ur_arm",
    srcs = ["ur_arm.cc"],
    hdrs = ["ur_arm.h"],
    visibility = DRIVER_USERS,
    deps = [
        ":rtde_client",
        ":urscript",
        "//robot/drivers/net:tcp_stream",
        "//robot/drivers/serial:byte_stream",
        "//robot/kinematics:arm_kinematics",
    ],
)

# The fake controller (tests, and --sim runs of the real driver code).
pb_cc_library(
    name = "fake_ur_controller",
    srcs = ["fake_ur_controller.cc"],
    hdrs = ["fake_ur_controller.h"],
    linkopts = ["-pthread"],
    visibility = DRIVER_USERS,
    deps = [
        ":rtde_protocol",
        ":urscript",
        "//robot/drivers/net:tcp_stream",
        "//robot/kinematics:ur5e",
        "//third_party/eigen",
    ],
)
