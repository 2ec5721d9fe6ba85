load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "epick_registers_test",
    srcs = ["epick_registers_test.cc"],
    deps = [
        "//robot/drivers/epick:epick_registers",
        "//robot/drivers/epick:fake_epick",
    ],
)

pb_cc_test(
    name = "epick_gripper_test",
    srcs = ["epick_gripper_test.cc"],
    deps = [
        "//robot/drivers/epick:epick_gripper",
        "//robot/drivers/epick:fake_epick",
        "//robot/drivers/epick:modbus_rtu_link",
    ],
)
