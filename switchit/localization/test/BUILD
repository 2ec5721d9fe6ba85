load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "tag_detector_test",
    srcs = ["tag_detector_test.cc"],
    deps = [
        "//geometry:primitives",
        "//perception/synthetic:depth_renderer",
        "//switchit/localization:tag_detector",
    ],
)

pb_cc_test(
    name = "panel_localizer_test",
    srcs = ["panel_localizer_test.cc"],
    deps = [
        "//perception/camera:pinhole_camera",
        "//switchit/localization:panel_localizer",
        "//switchit/sim:rendered_panel",
    ],
)
