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
