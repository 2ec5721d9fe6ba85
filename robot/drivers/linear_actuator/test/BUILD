load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "linear_actuator_test",
    srcs = ["linear_actuator_test.cc"],
    deps = [
        "//robot/drivers/linear_actuator:fake_lac",
        "//robot/drivers/linear_actuator:lac_protocol",
        "//robot/drivers/linear_actuator:linear_actuator",
        "//robot/drivers/serial:serial_port",
    ],
)
