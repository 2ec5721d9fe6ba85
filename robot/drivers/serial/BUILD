# Serial links: the byte-stream interface drivers talk through, a POSIX serial port, and the
# pseudo-terminal fake devices sit on.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

DRIVER_USERS = [
    "//robot:__subpackages__",
    "//switchit:__subpackages__",
    "//packing/cell:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "byte_stream",
    hdrs = ["byte_stream.h"],
    visibility = DRIVER_USERS,
)

pb_cc_library(
    name = "fd_io",
    srcs = ["fd_io.cc"],
    hdrs = ["fd_io.h"],
    visibility = ["//robot/drivers:__subpackages__"],
)

pb_cc_library(
    name = "serial_port",
    srcs = ["serial_port.cc"],
    hdrs = ["serial_port.h"],
    visibility = DRIVER_USERS,
    deps = [
        ":byte_stream",
        ":fd_io",
    ],
)

# For fake devices in tests (and --sim modes that run a driver against a fake).
pb_cc_library(
    name = "pseudo_terminal",
    srcs = ["pseudo_terminal.cc"],
    hdrs = ["pseudo_terminal.h"],
    visibility = DRIVER_USERS,
    deps = [
        ":byte_stream",
        ":fd_io",
    ],
)
