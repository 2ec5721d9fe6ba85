# TCP links: the byte stream of network devices (the UR controller's RTDE and secondary
# interfaces) and the loopback listener their fakes accept on.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "tcp_stream",
    srcs = ["tcp_stream.cc"],
    hdrs = ["tcp_stream.h"],
    visibility = [
        "//packing/cell:__subpackages__",
        "//robot:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        "//robot/drivers/serial:byte_stream",
        "//robot/drivers/serial:fd_io",
    ],
)
