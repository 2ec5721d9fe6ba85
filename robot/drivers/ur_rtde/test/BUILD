load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "rtde_protocol_test",
    srcs = ["rtde_protocol_test.cc"],
    deps = ["//robot/drivers/ur_rtde:rtde_protocol"],
)

pb_cc_test(
    name = "urscript_test",
    srcs = ["urscript_test.cc"],
    deps = ["//robot/drivers/ur_rtde:urscript"],
)

pb_cc_test(
    name = "rtde_client_test",
    srcs = ["rtde_client_test.cc"],
    deps = [
        "//robot/drivers/net:tcp_stream",
        "//robot/drivers/ur_rtde:fake_ur_controller",
        "//robot/drivers/ur_rtde:rtde_client",
    ],
)

pb_cc_test(
    name = "ur_arm_test",
    srcs = ["ur_arm_test.cc"],
    deps = [
        "//robot/drivers/ur_rtde:fake_ur_controller",
        "//robot/drivers/ur_rtde:ur_arm",
        "//robot/kinematics:ur5e",
    ],
)
