load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "button_zones_test",
    srcs = ["button_zones_test.cc"],
    deps = [
        "//geometry:pose",
        "//switchit/operation:button_zones",
    ],
)

pb_cc_test(
    name = "button_operation_test",
    srcs = ["button_operation_test.cc"],
    deps = ["//switchit/operation:button_operation"],
)

pb_cc_test(
    name = "panel_session_test",
    size = "medium",
    srcs = ["panel_session_test.cc"],
    deps = [
        "//switchit/operation:panel_session",
        "//switchit/sim:demo_panel",
        "//switchit/sim:physical_panel",
        "//switchit/sim:simulated_camera",
        "//switchit/sim:spec_zones",
    ],
)
