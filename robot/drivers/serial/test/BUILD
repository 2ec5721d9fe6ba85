load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "serial_port_test",
    srcs = ["serial_port_test.cc"],
    deps = [
        "//robot/drivers/serial:pseudo_terminal",
        "//robot/drivers/serial:serial_port",
    ],
)
