load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "protocol1_test",
    srcs = ["protocol1_test.cc"],
    deps = [
        "//robot/drivers/dynamixel:mx64",
        "//robot/drivers/dynamixel:protocol1",
    ],
)

pb_cc_test(
    name = "dynamixel_bus_test",
    srcs = ["dynamixel_bus_test.cc"],
    deps = [
        "//robot/drivers/dynamixel:dynamixel_bus",
        "//robot/drivers/dynamixel:fake_dynamixel",
        "//robot/drivers/dynamixel:mx64",
        "//robot/drivers/serial:serial_port",
    ],
)
