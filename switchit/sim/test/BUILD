load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "rendered_panel_test",
    srcs = ["rendered_panel_test.cc"],
    deps = [
        "//switchit/localization:tag_detector",
        "//switchit/sim:rendered_panel",
    ],
)

pb_cc_test(
    name = "physical_panel_test",
    srcs = ["physical_panel_test.cc"],
    deps = [
        "//perception/camera:pinhole_camera",
        "//switchit/primitives:executor",
        "//switchit/primitives:primitives",
        "//switchit/primitives/test:panel_in_front",
        "//switchit/sim:physical_panel",
        "//switchit/sim:rendered_panel",
        "//switchit/state:two_halves",
    ],
)
